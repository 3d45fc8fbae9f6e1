// Picking: the object or light marker under a pixel, from an ID buffer of the frame drawn at that one
// pixel (a click in the window).
#include "render/renderer.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "geometry/transforms.h"
#include "gl/scoped_state.h"
#include "render/pass_variants.h"
#include "render/raster_state.h"

namespace sp {

PickResult Renderer::pick(const Scene& scene, const FrameInput& frame, int x, int y) {
    PickResult result;
    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return result;
    // An R32UI colour buffer and a depth buffer the size of the frame; only the clicked pixel is drawn (scissor).
    gl::Renderbuffer ids = gl::makeRenderbuffer("pick ids"), depth = gl::makeRenderbuffer("pick depth");
    gl::renderbufferStorage(ids, GL_R32UI, frame.width, frame.height);
    gl::renderbufferStorage(depth, GL_DEPTH_COMPONENT24, frame.width, frame.height);
    const gl::Framebuffer fbo = gl::FramebufferBuilder("pick")
                                    .renderbuffer(GL_COLOR_ATTACHMENT0, ids)
                                    .renderbuffer(GL_DEPTH_ATTACHMENT, depth)
                                    .build();
    const gl::ScopedFramebuffer bound(fbo.id());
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
    for (size_t i = 0; i < scene.objects.size() && i < objects_.size(); ++i) {
        const SceneObject& obj = scene.objects[i];
        const ObjectGpu& og = objects_[i];
        if (!obj.visible || !og.mesh) continue;
        const CachedProgram* p = programs_.get(idVariant(obj.instances.total() > 1));
        if (!p) continue;
        ShadingSettings shading = effectiveShading(scene, obj);
        shading.wireframe = false;  // a click on a wireframe object's inside still picks it
        applyRasterState(shading, effectiveDepth(scene, obj));
        glUseProgram(p->id());
        setUniforms(*p, scene, obj, frame);
        glUniform1ui(p->location(UniformId::PickId), GLuint(i + 1));
        og.mesh->drawTriangles(obj.instances.total());
    }
    if (scene.debug.show_lights)
        if (const CachedProgram* p = programs_.get(idVariant(false))) drawLightMarkers(scene, frame, p);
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
