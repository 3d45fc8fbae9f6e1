// Picking (render/picker.h): the ID pass at one pixel.
#include "render/picker.h"

#include "gl/scoped_state.h"
#include "render/object_uniforms.h"
#include "render/pass_variants.h"
#include "render/raster_state.h"

namespace sp {

void Picker::ensureTarget(int width, int height) {
    if (target_ && target_->width == width && target_->height == height) return;
    target_.reset();  // the old one's memory first
    Target t;
    t.width = width;
    t.height = height;
    t.ids = gl::makeRenderbuffer("pick ids");
    t.depth = gl::makeRenderbuffer("pick depth");
    gl::renderbufferStorage(t.ids, GL_R32UI, width, height);
    gl::renderbufferStorage(t.depth, GL_DEPTH_COMPONENT24, width, height);
    t.fbo = gl::FramebufferBuilder("pick")
                .renderbuffer(GL_COLOR_ATTACHMENT0, t.ids)
                .renderbuffer(GL_DEPTH_ATTACHMENT, t.depth)
                .build();
    target_ = std::move(t);
}

PickResult Picker::pick(const Scene& scene, const FrameInput& frame, int x, int y, const PassContext& context,
                        const DebugOverlays& overlays) {
    PickResult result;
    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return result;
    // An R32UI colour buffer and a depth buffer the size of the frame; only the clicked pixel is drawn (scissor).
    ensureTarget(frame.width, frame.height);
    const gl::ScopedFramebuffer bound(target_->fbo.id());
    const gl::ScopedViewport viewport(0, 0, frame.width, frame.height);
    // Whatever the caller left (the UI's blending, say), IDs are written as they are.
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, 1, 1);
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, zero);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& obj = scene.objects[i];
        const GpuMesh* mesh = context.mesh(i);
        if (!obj.visible || !mesh) continue;
        const CachedProgram* p = context.programs.get(idVariant(obj.instances.total() > 1));
        if (!p) continue;
        ShadingSettings shading = effectiveShading(scene, obj);
        shading.wireframe = false;  // a click on a wireframe object's inside still picks it
        applyRasterState(shading, effectiveDepth(scene, obj));
        glUseProgram(p->id());
        setObjectUniforms(*p, scene, obj, frame);
        glUniform1ui(p->location(UniformId::PickId), GLuint(i + 1));
        mesh->drawTriangles(obj.instances.total());
    }
    if (scene.debug.show_lights)
        if (const CachedProgram* p = context.programs.get(idVariant(false)))
            overlays.drawLightMarkers(scene, frame, context.programs, p);
    restoreRasterState();
    GLuint id = 0;
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(x, y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &id);
    glDisable(GL_SCISSOR_TEST);
    if (id > 0x10000) result.light = int(id - 0x10001);
    else if (id > 0) result.object = int(id - 1);
    return result;
}

}  // namespace sp
