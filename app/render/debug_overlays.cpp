// The debug overlays (render/debug_overlays.h): what each draws and how.
#include "render/debug_overlays.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "geometry/builtin_meshes.h"
#include "geometry/transforms.h"
#include "gl/scoped_state.h"
#include "render/object_uniforms.h"
#include "render/pass_variants.h"
#include "render/raster_state.h"

namespace sp {

void DebugOverlays::prepare(const Scene& scene, const ProgramFor& program) {
    if (scene.debug.axes || scene.debug.light_lines || scene.debug.observer) program(gizmoVariant());
    if (scene.debug.normal_lines > 0.0f)
        for (const SceneObject& o : scene.objects) program(normalLinesVariant(o.instances.total() > 1));
    // The light markers' program (the selection outline's is built at its first draw: the window's alone).
    if (scene.debug.show_lights) {
        program(unlitVariant(scene));
        if (!marker_mesh_)
            if (auto sphere = makeBuiltinMesh("sphere", 12)) marker_mesh_ = std::make_unique<GpuMesh>(*sphere);
    }
}

int DebugOverlays::draw(const Scene& scene, const FrameInput& frame, const PassContext& context,
                        const DrawScene& draw_scene) {
    int calls = 0;
    if (scene.debug.normal_lines > 0.0f) calls += drawNormalLines(scene, frame, context);
    if (scene.debug.show_lights) drawLightMarkers(scene, frame, context.programs, nullptr);
    drawGizmos(scene, frame, context.programs);
    if (frame.selected_object >= 0 && size_t(frame.selected_object) < scene.objects.size())
        drawOutline(scene, size_t(frame.selected_object), frame, context);
    restoreRasterState();
    if (scene.debug.observer && !in_observer_) drawObserver(scene, frame, context.programs, draw_scene);
    return calls;
}

void DebugOverlays::drawGizmos(const Scene& scene, const FrameInput& frame, ProgramCache& programs) {
    if (!scene.debug.axes && !scene.debug.light_lines) return;
    const CachedProgram* p = programs.get(gizmoVariant());
    if (!p) return;
    std::vector<GizmoLine> lines;
    if (scene.debug.axes) lines = axisLines();
    if (scene.debug.light_lines) {
        const std::vector<GizmoLine> l = lightLines(scene, frame.selected_object >= 0 ? frame.selected_object : 0);
        lines.insert(lines.end(), l.begin(), l.end());
    }
    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    gizmos_.draw(*p, lines, projectionMatrix(scene.camera, aspect) * viewMatrix(scene.camera), gizmoLineWidth(frame.height));
    restoreRasterState();
}

void DebugOverlays::drawObserver(const Scene& scene, const FrameInput& frame, ProgramCache& programs,
                                 const DrawScene& draw_scene) {
    const CachedProgram* p = programs.get(gizmoVariant());
    if (!p) return;
    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    const InsetRect r = observerInset(frame.origin_x, frame.origin_y, frame.width, frame.height);
    // Within the caller's scissor (a split view's half), if it has one.
    GLboolean had_scissor = glIsEnabled(GL_SCISSOR_TEST);
    GLint box[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_SCISSOR_BOX, box);
    auto clip = [&](int x, int y, int w, int h) {
        int x0 = x, y0 = y, x1 = x + w, y1 = y + h;
        if (had_scissor) {
            x0 = std::max(x0, box[0]);
            y0 = std::max(y0, box[1]);
            x1 = std::min(x1, box[0] + box[2]);
            y1 = std::min(y1, box[1] + box[3]);
        }
        glScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
    };
    glEnable(GL_SCISSOR_TEST);
    // A 2-pixel light frame, then the inset drawn as a frame of its own.
    clip(r.x - 2, r.y - 2, r.width + 4, r.height + 4);
    glClearColor(0.85f, 0.85f, 0.85f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    clip(r.x, r.y, r.width, r.height);
    Scene observed = scene;
    observed.camera = observerCamera(scene.camera, aspect);
    FrameInput inset = frame;
    inset.origin_x = r.x;
    inset.origin_y = r.y;
    inset.width = r.width;
    inset.height = r.height;
    inset.selected_object = -1;
    in_observer_ = true;
    draw_scene(observed, inset);
    in_observer_ = false;
    const float inset_aspect = float(r.width) / float(std::max(r.height, 1));
    glViewport(r.x, r.y, r.width, r.height);
    gizmos_.draw(*p, frustumLines(scene.camera, aspect),
                 projectionMatrix(observed.camera, inset_aspect) * viewMatrix(observed.camera), gizmoLineWidth(frame.height));
    restoreRasterState();
    glViewport(frame.origin_x, frame.origin_y, frame.width, frame.height);
    if (had_scissor) glScissor(box[0], box[1], box[2], box[3]);
    else glDisable(GL_SCISSOR_TEST);
}

void DebugOverlays::drawLightMarkers(const Scene& scene, const FrameInput& frame, ProgramCache& programs,
                                     const CachedProgram* id_program) const {
    const CachedProgram* unlit = id_program ? id_program : programs.get(unlitVariant(scene));
    if (!marker_mesh_ || !unlit) return;
    applyRasterState(ShadingSettings{}, DepthSettings{});
    glUseProgram(unlit->id());
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const Light& light = scene.lights[l];
        // A sphere whose radius grows with its distance from the eye: about the same size on screen.
        const float d = glm::distance(toGlm(light.position), toGlm(scene.camera.position));
        SceneObject marker;
        marker.transform.translate = light.position;
        const float r = std::max(0.02f * d, 1e-4f);
        marker.transform.scale = {r, r, r};
        // Its colour, brought into [0, 1] by its largest channel; a disabled light is dark grey.
        const float peak = std::max({light.color[0], light.color[1], light.color[2], 1.0f});
        marker.material.color = light.enabled ? Vec3{light.color[0] / peak, light.color[1] / peak, light.color[2] / peak}
                                              : Vec3{0.25f, 0.25f, 0.25f};
        setObjectUniforms(*unlit, scene, marker, frame);
        if (id_program) glUniform1ui(unlit->location(UniformId::PickId), GLuint(0x10000 + l + 1));
        marker_mesh_->drawTriangles();
    }
}

namespace {
// The stencil bits of the bound draw framebuffer (the window's or an offscreen target's).
int stencilBits() {
    GLint fbo = 0, bits = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    GLint type = GL_NONE;
    const GLenum attachment = fbo ? GL_STENCIL_ATTACHMENT : GL_STENCIL;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_NONE) return 0;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &bits);
    return bits;
}
}  // namespace

void DebugOverlays::drawOutline(const Scene& scene, size_t i, const FrameInput& frame,
                                const PassContext& context) const {
    const GpuMesh* mesh = context.mesh(i);
    const CachedProgram* unlit = context.programs.get(unlitVariant(scene));
    if (!mesh || !unlit || !scene.objects[i].visible) return;
    // The selection's silhouette in orange, 2 pixels wide, over what hides it: the object marks the
    // stencil buffer, then is drawn shifted by 2 pixels in 8 directions where it left no mark.
    SceneObject shown = scene.objects[i];
    shown.material.color = {1.0f, 0.55f, 0.1f};
    shown.material.use_vertex_color = false;
    const int copies = shown.instances.total();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(unlit->id());
    setObjectUniforms(*unlit, scene, shown, frame);
    if (stencilBits() == 0) {
        // No stencil buffer to mask with: the object's edges instead.
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        mesh->drawTriangles(copies);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        return;
    }
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    mesh->drawTriangles(copies);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    const glm::mat4 projection = projectionMatrix(scene.camera, aspect);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            if (!dx && !dy) continue;
            // A shift of 2 pixels in normalized device coordinates: x' = x + t w in clip space.
            const glm::vec3 t(4.0f * float(dx) / float(frame.width), 4.0f * float(dy) / float(frame.height), 0.0f);
            const glm::mat4 shifted = glm::translate(glm::mat4(1.0f), t) * projection;
            glUniformMatrix4fv(unlit->location(UniformId::Projection), 1, GL_FALSE, glm::value_ptr(shifted));
            mesh->drawTriangles(copies);
        }
    glDisable(GL_STENCIL_TEST);
    glDepthMask(GL_TRUE);
}

int DebugOverlays::drawNormalLines(const Scene& scene, const FrameInput& frame, const PassContext& context) const {
    applyRasterState(ShadingSettings{}, DepthSettings{});
    int calls = 0;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& obj = scene.objects[i];
        const GpuMesh* mesh = context.mesh(i);
        if (!obj.visible || !mesh) continue;
        const CachedProgram* p = context.programs.get(normalLinesVariant(obj.instances.total() > 1));
        if (!p) continue;
        glUseProgram(p->id());
        setObjectUniforms(*p, scene, obj, frame);
        glUniform1f(p->location(UniformId::NormalLineLength), scene.debug.normal_lines);
        mesh->drawVertices(obj.instances.total());
        ++calls;
    }
    return calls;
}

}  // namespace sp
