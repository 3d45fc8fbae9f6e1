// The sky's geometry: the direction through a pixel and the cube-map texel it reads. The pixel
// inspector's probe and its evaluation use it (render/renderer_probe.cpp, inspect/fragment_inspector.cpp);
// shaders/skybox.frag is its GLSL twin, and the GPU's own cube-map lookup is what cubeMapTexel writes out.
#pragma once

#include <glm/glm.hpp>

namespace sp {

// The direction seen through a point (x, y) in NDC: d = (P R)^-1 (x, y, 1, 1), divided by its w and
// normalized, with R the rotation of the view matrix alone (the sky does not move with the eye).
glm::vec3 skyDirection(const glm::mat4& view, const glm::mat4& projection, glm::vec2 ndc);

// The cube-map lookup of the OpenGL specification (4.5 core, section 8.13, table 8.19): the face is the
// direction's major axis ma, and on it (s, t) = ((sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2) with
//   +X: sc = -z, tc = -y    -X: sc = +z, tc = -y
//   +Y: sc = +x, tc = +z    -Y: sc = +x, tc = -z
//   +Z: sc = +x, tc = -y    -Z: sc = -x, tc = -y
// A tie between axes goes to x, then y. The texel of a face of size x size texels is
// (floor(s size), floor(t size)), clamped to the face: its column and its row in the face as it was
// uploaded (row 0 the image file's first, top row).
struct CubeMapTexel {
    int face = 0;  // 0..5: +X, -X, +Y, -Y, +Z, -Z (GL_TEXTURE_CUBE_MAP_POSITIVE_X + face)
    glm::vec2 st{0.5f};
    glm::ivec2 texel{0};
};
CubeMapTexel cubeMapTexel(glm::vec3 d, int size);

// "+X", "-X", "+Y", "-Y", "+Z", "-Z".
const char* cubeFaceName(int face);

}  // namespace sp
