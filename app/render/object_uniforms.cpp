#include "render/object_uniforms.h"

#include <cmath>

#include "render/uniform_table.h"

namespace sp {

void setObjectUniforms(const CachedProgram& p, const Scene& scene, const SceneObject& object, const FrameInput& frame,
                       const Surface* surface) {
    setDrawUniforms(p.locations(), uniformInputs(scene, object, frame.width, frame.height, frame.time_seconds, surface));

    // A custom program's own uniforms: the scene's [uniforms] value, else the annotation's default.
    for (const CustomUniform& u : p.custom_uniforms) {
        float v[4] = {0, 0, 0, 0};
        auto it = scene.uniforms.find(u.name);
        for (int i = 0; i < u.components; ++i)
            v[i] = it != scene.uniforms.end() && size_t(i) < it->second.values.size() ? float(it->second.values[size_t(i)])
                                                                                     : u.defaults[size_t(i)];
        switch (u.type) {
            case GL_FLOAT: glUniform1f(u.location, v[0]); break;
            case GL_FLOAT_VEC2: glUniform2fv(u.location, 1, v); break;
            case GL_FLOAT_VEC3: glUniform3fv(u.location, 1, v); break;
            case GL_FLOAT_VEC4: glUniform4fv(u.location, 1, v); break;
            case GL_INT: glUniform1i(u.location, int(std::lround(v[0]))); break;
            case GL_BOOL: glUniform1i(u.location, v[0] != 0.0f ? 1 : 0); break;
            default: break;
        }
    }
}

}  // namespace sp
