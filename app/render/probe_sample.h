// What the pixel inspector's probe read at one pixel: the fragment that won
// it, as the probe variants of the shaders wrote it (shaders/probe.glsl), and
// the triangle it came from, read back from the mesh's buffers. Plain values,
// no GL: inspect/fragment_inspector.h evaluates the formulas from them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "geometry/cube_map.h"
#include "geometry/mesh_data.h"
#include "render/variant_flags.h"
#include "scene/file_material.h"
#include "scene/scene.h"

namespace sp {

// What the fragment's program was specialized for: the variant's own flags (render/variant_flags.h),
// copied whole, and the shading model it was drawn as.
struct ProbeProgram : VariantFlags {
    ShadingModel model = ShadingModel::Phong;  // Custom: drawn by the probe as Phong (geometry only)
};

// A texture slot's size and levels, for the mip level of the derivatives.
struct ProbeTexture {
    int width = 0, height = 0, levels = 0;  // 0: no texture in the slot
};

struct ProbeSample {
    int x = 0, y = 0;  // the pixel, GL's window coordinates (origin bottom-left)
    // Observer: the pixel is in the [debug] observer inset (render/gizmos.h), a picture of another camera.
    enum class Hit { Background, Object, LightMarker, Observer } hit = Hit::Background;
    int light_marker = -1;  // Hit::LightMarker: which light

    // Hit::Object: what was drawn there.
    int object = -1;
    int part = -1;           // a model file's material part; -1: the object's own surface
    std::string part_material;
    uint32_t triangle = 0;   // in the mesh's triangles (gl_PrimitiveID + the part's first / 3)
    int instance = 0;        // gl_InstanceID
    std::array<uint32_t, 3> indices{};  // its vertex indices
    std::array<Vertex, 3> vertices{};   // as in the vertex buffer (object space)
    bool front_facing = true;
    ProbeProgram program;
    Surface surface;  // the material, textures and normal map the fragment was drawn with
    ProbeTexture diffuse_texture;

    // The fragment's quantities (shaders/probe.glsl).
    glm::vec3 p{0.0f};         // world position
    float frag_z = 0.0f;       // gl_FragCoord.z: the depth-buffer value before quantization
    glm::vec3 n_interp{0.0f};  // interpolated normal (the face normal for flat)
    glm::vec3 n{0.0f};         // after normal mapping
    glm::vec2 uv_in{0.0f}, uv{0.0f};  // interpolated; after parallax
    glm::vec3 texel{1.0f};     // the diffuse map at uv (1 without one)
    float specular_scale = 1.0f;
    glm::vec3 base{0.0f};      // C_o before the texture (Phong: material or vertex colour)
    glm::vec4 uv_derivatives{0.0f};  // dFdx(uv), dFdy(uv)
    glm::vec3 sky{0.0f};       // sky(R): the skybox texel or the background colour
    glm::vec3 normal_texel{0.5f, 0.5f, 1.0f};
    float height = 0.0f;       // the height map at uv_in (parallax)
    glm::vec3 tangent{1.0f, 0.0f, 0.0f};
    float handedness = 1.0f;

    // Hit::Background under a skybox: what the sky shows there (render/renderer_probe.cpp).
    struct Sky {
        glm::vec3 direction{0.0f, 0.0f, -1.0f};
        int face_size = 0;
        CubeMapTexel lookup;
        std::optional<glm::vec3> texel_color;  // level 0's texel, read back (GL 4.5)
    };
    std::optional<Sky> sky_hit;

    glm::vec3 probe_color{0.0f};  // what the probe's own colour output holds (single-sampled)
    // What the caller's framebuffer holds at the pixel (0..255), when it read it.
    std::optional<std::array<int, 3>> framebuffer;
    bool exact = false;  // drawn again with the frame's own viewport: the fast probe disagreed with the frame
};

}  // namespace sp
