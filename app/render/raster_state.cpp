#include "render/raster_state.h"

namespace sp {

static GLenum glDepthFunction(DepthFunc f) {
    switch (f) {
        case DepthFunc::Less: return GL_LESS;
        case DepthFunc::LEqual: return GL_LEQUAL;
        case DepthFunc::Greater: return GL_GREATER;
        case DepthFunc::GEqual: return GL_GEQUAL;
        case DepthFunc::Equal: return GL_EQUAL;
        case DepthFunc::NotEqual: return GL_NOTEQUAL;
        case DepthFunc::Always: return GL_ALWAYS;
        case DepthFunc::Never: return GL_NEVER;
    }
    return GL_LESS;
}

// The z-buffer and face culling as the object's (effective) settings say.
void applyRasterState(const ShadingSettings& shading, const DepthSettings& depth) {
    if (depth.test) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(glDepthFunction(depth.func));
    } else {
        glDisable(GL_DEPTH_TEST);  // (GL also stops depth writes then: the draw order decides)
    }
    glDepthMask(depth.write ? GL_TRUE : GL_FALSE);
    if (shading.cull_backfaces) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glPolygonMode(GL_FRONT_AND_BACK, shading.wireframe ? GL_LINE : GL_FILL);
}

void restoreRasterState() {
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glEnable(GL_DEPTH_TEST);
    glUseProgram(0);
    glBindVertexArray(0);
}

}  // namespace sp
