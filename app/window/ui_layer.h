// Dear ImGui's output as a cached layer over the 3D frame.
//
// On llvmpipe every pixel of a panel is blended on the CPU: drawing the
// panels costs about 2.4 ms of a 17 ms frame at 1280x720. Most frames show
// the same panels as the frame before, so the layer keeps them in a texture
// and re-renders it only when ImGui's draw data changes. The panels are
// opaque (setOpaqueStyle), so every frame copies the texture into the
// rectangles they cover, without blending.
#pragma once

#include <cstdint>
#include <vector>

#include <imgui.h>

#include "gl/gl_objects.h"
#include "gl/shader_program.h"

namespace sp {

class UiLayer {
public:
    // Throws std::runtime_error with the diagnostics if the composite program does not build.
    explicit UiLayer(const std::string& shader_dir);

    // Draws `data` over the bound framebuffer (0), of size width x height pixels.
    void draw(ImDrawData* data, int width, int height);

    uint64_t rerenders() const { return rerenders_; }  // how often the cache was refreshed

    // Forces the next draw to re-render: textures the panels show changed
    // contents under names the draw data may still hold.
    void invalidate() { valid_ = false; }

    // Opaque window, popup and title backgrounds, square corners, no
    // anti-aliased fringes: what lets the layer copy instead of blend.
    static void setOpaqueStyle(ImGuiStyle& style);

    // ImGui draws glyphs at whole pixels, so nearest sampling of its font
    // texture shows the same text as linear, and llvmpipe fetches one texel,
    // not four. Call once the backend has made the texture.
    static void sampleFontNearest();

private:
    void resize(int width, int height);                      // the layer's texture and framebuffer, of the window's size
    void rerender(ImDrawData* data, int width, int height);  // the panels into the layer, and the rectangles they cover
    struct Rect {
        int x0, y0, x1, y1;  // framebuffer pixels, origin bottom left
        bool blend = false;  // the foreground list (split labels, the probe marker): not opaque, blended
    };
    static uint64_t hashDrawData(const ImDrawData* data, int width, int height);

    gl::Program program_;
    gl::Texture texture_;
    gl::Framebuffer fbo_;
    gl::VertexArray vao_;
    gl::Buffer quads_;
    int width_ = 0, height_ = 0;
    uint64_t hash_ = 0;
    bool valid_ = false;
    std::vector<Rect> rects_;
    GLsizei quad_vertices_ = 0;
    GLsizei blended_vertices_ = 0;  // the last ones of the quads: drawn with blending
    uint64_t rerenders_ = 0;
};

}  // namespace sp
