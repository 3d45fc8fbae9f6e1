// The pixel inspector's CPU half: a probed fragment (render/probe_sample.h) and the
// scene evaluated again by the course's formulas (formulas.h), term by term,
// with each formula written out with its numbers. The final colour is what
// the shaders compute from the same inputs, so it can be checked against the
// framebuffer (tests/headless/inspector_test.cpp does, for every shipped preset).
//
// Where the numbers come from depends on the shading model, and the result
// says so (`evaluated_at`): Phong lights the fragment itself; Gouraud lights
// the triangle's three vertices and interpolates the terms with the
// barycentric coordinates; flat lights the face once, at its centroid, with
// its geometric normal. The texture colour and specular map are read per
// fragment in all three.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "inspect/formulas.h"
#include "render/probe_sample.h"
#include "scene/scene.h"

namespace sp {

// One term's value and its formula with the numbers filled in
// ("alpha_d (n . u_l)+ C_l C_o = 0.7 x 0.83 x (1, 1, 1) x (0.8, 0.5, 0.3) = (0.46, 0.29, 0.17)").
struct TermValue {
    glm::vec3 value{0.0f};
    std::string formula;
};

struct LightInspection {
    int index = 0;  // in scene.lights
    bool enabled = true;
    glm::vec3 u_l{0.0f}, u_r{0.0f};
    float distance = 0.0f, attenuation = 1.0f;
    std::string attenuation_formula;  // 1 - min(d / d_att, 1) with its numbers, and C_l after it
    glm::vec3 c_l{0.0f};  // after attenuation
    float n_dot_l = 0.0f, r_dot_v = 0.0f;
    TermValue ambient, diffuse, specular;  // as they enter the fragment's colour
};

// One vertex through the transformation chain: local -> world (Model) -> eye (View) -> clip
// (Projection) -> NDC (/ w) -> window (the viewport: x_w = (x_ndc + 1) W / 2, y_w = (y_ndc + 1) H / 2,
// z_w = (z_ndc + 1) / 2; origin bottom-left as GL counts).
struct VertexTrace {
    uint32_t index = 0;
    glm::vec3 local{0.0f}, world{0.0f};
    glm::vec4 eye{0.0f}, clip{0.0f};
    glm::vec3 ndc{0.0f}, window{0.0f};
};

// The matrices the frame was drawn with, and what each comes from.
struct MatrixChain {
    glm::mat4 model{1.0f}, view{1.0f}, projection{1.0f}, mvp{1.0f};
    std::string model_formula, view_formula, projection_formula;
};

struct MipInspection {
    bool sampled = false;  // a diffuse texture is read
    float lambda = 0.0f;   // after bias and clamps
    float level = 0.0f;    // the level read; between two levels for *_mipmap_linear
    std::string how;
};

// A sky pixel (a background under a skybox): the direction through the pixel's centre, the face and
// texel the cube-map lookup reads there (geometry/cube_map.h), and that texel's colour when read back.
struct SkyInspection {
    glm::vec3 direction{0.0f};
    std::string face;  // "+X" ... "-Z"
    int face_size = 0;
    glm::vec2 st{0.0f};
    glm::ivec2 texel{0};
    std::optional<glm::vec3> texel_color;
    std::string formula;  // d = normalize((P R)^-1 (x_ndc, y_ndc, 1, 1)) with its numbers
};

// Normal mapping at the fragment (textures.glsl's tangentFrame and mappedNormal): the map's texel, the
// tangent-space normal n_tangent = 2 texel - 1 (x, y scaled by the strength), the frame T, B, N
// (T re-orthonormalized against N, B = w (N x T)) and the mapped normal n = normalize(TBN n_tangent).
struct NormalMapInspection {
    glm::vec3 texel{0.5f, 0.5f, 1.0f}, n_tangent{0.0f, 0.0f, 1.0f}, t{1, 0, 0}, b{0, 1, 0}, n_geometric{0, 0, 1}, n{0, 0, 1};
    float handedness = 1.0f;
    std::string formula;
};

// Parallax at the fragment: the height h at uv, the unit vector to the eye in tangent space V_tangent =
// TBN^T (p_eye - p) / |...|, and the offset uv' - uv; for steep and occlusion the layers and how many
// the march went down (|uv_top - uv'| / |step|, fractional where occlusion interpolates).
struct ParallaxInspection {
    std::string mode;
    float h = 0.0f, scale = 0.0f;
    glm::vec3 v_tangent{0.0f, 0.0f, 1.0f};
    glm::vec2 offset{0.0f};
    int layers = 0;
    float layers_down = 0.0f;
    std::string formula;
};

struct Inspection {
    std::string hit = "background";  // "object", "light_marker", "background"
    std::optional<SkyInspection> sky_hit;  // background under a skybox
    int x = 0, y = 0;                // in the image, origin top-left (as --probe takes them)
    // Hit object.
    int object = -1;
    std::string object_label;
    std::string material;  // the file material's name, for a model drawn with its materials
    uint32_t triangle = 0;
    int instance = 0;
    std::array<uint32_t, 3> indices{};
    glm::vec3 barycentric{0.0f};
    formulas::TriangleAreas areas;  // the world-space areas the barycentrics are ratios of
    std::string barycentric_formula;
    std::string shading_model;  // flat, gouraud, phong, custom
    std::string evaluated_at;   // "fragment", "vertices", "face"
    std::vector<std::string> notes;

    glm::vec3 p{0.0f}, n_interp{0.0f}, n{0.0f}, u_v{0.0f};
    glm::vec2 uv_in{0.0f}, uv{0.0f};
    glm::vec3 texel{1.0f};
    float specular_scale = 1.0f;
    MipInspection mip;
    std::optional<NormalMapInspection> normal_map;
    std::optional<ParallaxInspection> parallax;
    glm::vec3 c_o{0.0f};  // the surface colour (Phong: at the fragment; Gouraud: interpolated; flat: the face's)
    std::vector<LightInspection> lights;
    TermValue ambient, diffuse, specular, lit;  // the sums over the lights, and ambient + diffuse + specular
    // After lighting (each only when on).
    bool environment = false;
    float k = 0.0f;
    glm::vec3 reflected{0.0f}, sky{0.0f};
    TermValue after_environment;
    int toon_levels = 0;
    TermValue after_toon;
    bool fog = false;
    float g = 0.0f;
    TermValue after_fog;

    std::string debug_view = "shaded";
    bool evaluated = true;  // false: a view or shader the inspector does not evaluate (mip_levels, custom)

    MatrixChain matrices;
    std::array<VertexTrace, 3> trace;  // the triangle's vertices through the chain

    float z_eye = 0.0f, z_ndc = 0.0f, depth = 0.0f, frag_z = 0.0f;
    uint32_t depth_bits = 0;

    glm::vec3 final_color{0.0f};  // clamped to [0, 1]
    std::array<int, 3> final_255{};
    std::array<int, 3> probe_255{};  // the probe's own (single-sampled) colour output
    std::optional<std::array<int, 3>> framebuffer;
};

// `frame_width`, `frame_height`: the frame's size (the projection's aspect; the flipped y).
Inspection inspectFragment(const Scene& scene, const ProbeSample& sample, int frame_width, int frame_height);

// The matrices of object `object` in a frame of that size (Model = T R S, View = look-at, the projection).
MatrixChain matrixChain(const Scene& scene, size_t object, int frame_width, int frame_height);
// A point of the object's mesh (object space) through the chain, for a frame of that size.
VertexTrace traceVertex(const MatrixChain& m, const glm::vec3& local, const glm::vec3& instance_offset, int frame_width,
                        int frame_height);

// Numbers as the panel and the formulas print them: 3 significant digits, "(a, b, c)" for vectors.
std::string formatNumber(float v);
std::string formatVector(const glm::vec3& v);
std::string formatVector(const glm::vec2& v);  // "(x, y)"
// The projection matrix in the notes' form with θ = fov_y and r = W / H named, then their numbers.
std::string projectionFormula(const CameraSettings& c, int frame_width, int frame_height);

}  // namespace sp
