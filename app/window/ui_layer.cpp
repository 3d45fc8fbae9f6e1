#include "window/ui_layer.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <backends/imgui_impl_opengl3.h>

#include "core/hash.h"
#include "gl/scoped_state.h"

namespace sp {


UiLayer::UiLayer(const std::string& shader_dir)
    : vao_(gl::makeVertexArray("ui layer quads")), quads_(gl::makeBuffer("ui layer quad vertices")) {
    namespace fs = std::filesystem;
    std::vector<gl::StageSource> stages = {
        {GL_VERTEX_SHADER, expandShaderFile((fs::path(shader_dir) / "ui_composite.vert").string(), {})},
        {GL_FRAGMENT_SHADER, expandShaderFile((fs::path(shader_dir) / "ui_composite.frag").string(), {})}};
    gl::BuildResult built = gl::buildProgram(stages, "ui composite");
    if (!built.program) {
        std::string msg = "the UI composite program does not build:";
        for (const auto& d : built.diagnostics) msg += "\n" + d.format();
        throw std::runtime_error(msg);
    }
    program_ = std::move(*built.program);
    glBindVertexArray(vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, quads_.id());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    glBindVertexArray(0);
}

uint64_t UiLayer::hashDrawData(const ImDrawData* d, int width, int height) {
    Fnv1a h;
    h.value(width);
    h.value(height);
    h.value(d->CmdListsCount);
    for (int i = 0; i < d->CmdListsCount; ++i) {
        const ImDrawList* list = d->CmdLists[i];
        h.bytes(list->VtxBuffer.Data, size_t(list->VtxBuffer.Size) * sizeof(ImDrawVert));
        h.bytes(list->IdxBuffer.Data, size_t(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            h.value(cmd.ClipRect);
            h.value(cmd.TextureId);
            h.value(cmd.VtxOffset);
            h.value(cmd.IdxOffset);
            h.value(cmd.ElemCount);
            h.value(cmd.UserCallback);
        }
    }
    return h.h;
}

void UiLayer::resize(int width, int height) {
    texture_.reset();
    fbo_.reset();
    texture_ = gl::makeTexture2D("ui layer");
    const GLuint id = texture_.id();
    glBindTexture(GL_TEXTURE_2D, id);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    fbo_ = gl::FramebufferBuilder("ui layer").texture(GL_COLOR_ATTACHMENT0, id).build();
    width_ = width;
    height_ = height;
    valid_ = false;
}

void UiLayer::rerender(ImDrawData* data, int width, int height) {
    // ImGui's own blending over transparent black leaves premultiplied colour and the right alpha.
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, width, height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(data);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // The rectangles it covers: each draw list's vertex bounds (its clip
    // rectangles can span the whole viewport).
    rects_.clear();
    const float sx = data->FramebufferScale.x, sy = data->FramebufferScale.y;
    for (int i = 0; i < data->CmdListsCount; ++i) {
        const ImDrawList* list = data->CmdLists[i];
        float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
        for (const ImDrawVert& v : list->VtxBuffer) {
            x0 = std::min(x0, v.pos.x - data->DisplayPos.x);
            y0 = std::min(y0, v.pos.y - data->DisplayPos.y);
            x1 = std::max(x1, v.pos.x - data->DisplayPos.x);
            y1 = std::max(y1, v.pos.y - data->DisplayPos.y);
        }
        if (x1 <= x0 || y1 <= y0) continue;
        Rect r{std::max(0, int(x0 * sx)), std::max(0, height - int(y1 * sy + 0.999f)),
               std::min(width, int(x1 * sx + 0.999f)), std::min(height, height - int(y0 * sy)),
               list == ImGui::GetForegroundDrawList() || list == ImGui::GetBackgroundDrawList()};
        if (r.x1 > r.x0 && r.y1 > r.y0) rects_.push_back(r);
    }
    // Opaque rectangles first, then the blended ones over them.
    std::stable_partition(rects_.begin(), rects_.end(), [](const Rect& r) { return !r.blend; });
    ++rerenders_;
    // The quads change with the rectangles only: uploading them every
    // frame would make llvmpipe wait for the frame still using them.
    std::vector<float> v;
    blended_vertices_ = 0;
    for (const Rect& r : rects_) {
        if (r.blend) blended_vertices_ += 6;
        const float x0 = float(r.x0), y0 = float(r.y0), x1 = float(r.x1), y1 = float(r.y1);
        v.insert(v.end(), {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1});
    }
    glBindBuffer(GL_ARRAY_BUFFER, quads_.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    quad_vertices_ = GLsizei(v.size() / 2);
}

void UiLayer::draw(ImDrawData* data, int width, int height) {
    if (!data || data->CmdListsCount == 0 || width <= 0 || height <= 0) return;
    if (width != width_ || height != height_) resize(width, height);
    const uint64_t hash = hashDrawData(data, width, height);
    if (!valid_ || hash != hash_) {
        rerender(data, width, height);
        hash_ = hash;
        valid_ = true;
    }
    // Composite: the panels are opaque (setOpaqueStyle), so each rectangle is
    // copied, not blended: llvmpipe writes the pixels without reading them.
    if (quad_vertices_ == 0) return;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glUseProgram(program_.id());
    glUniform2f(glGetUniformLocation(program_.id(), "framebuffer_size"), float(width), float(height));
    glUniform1i(glGetUniformLocation(program_.id(), "ui_layer"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_.id());
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, quad_vertices_ - blended_vertices_);
    if (blended_vertices_ > 0) {
        // The layer holds premultiplied colour (ImGui's blending over transparent black).
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDrawArrays(GL_TRIANGLES, quad_vertices_ - blended_vertices_, blended_vertices_);
        glDisable(GL_BLEND);
    }
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
}

void UiLayer::setOpaqueStyle(ImGuiStyle& style) {
    for (ImGuiCol c : {ImGuiCol_WindowBg, ImGuiCol_ChildBg, ImGuiCol_PopupBg, ImGuiCol_TitleBg, ImGuiCol_TitleBgActive,
                       ImGuiCol_TitleBgCollapsed, ImGuiCol_MenuBarBg})
        style.Colors[c].w = 1.0f;
    // A modal (the unsaved-changes prompt) does not dim the view: the layer would copy the dimmed
    // screen as one opaque panel, and the scene is what the question is about.
    style.Colors[ImGuiCol_ModalWindowDimBg].w = 0.0f;
    style.WindowRounding = 0.0f;
    style.PopupRounding = 0.0f;
    style.ChildRounding = 0.0f;
    // Anti-aliased borders would bleed half a pixel outside the opaque rectangles.
    style.AntiAliasedLines = false;
    style.AntiAliasedFill = false;
}

}  // namespace sp

namespace sp {

void UiLayer::sampleFontNearest() {
    const GLuint font = GLuint(reinterpret_cast<uintptr_t>(ImGui::GetIO().Fonts->TexID));
    if (!font) return;
    glBindTexture(GL_TEXTURE_2D, font);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace sp
