// The one scene state of Shader Playground.
//
// Presets load into it and save from it (preset.h), the UI edits it, and the
// renderer only reads it. It holds no GL handles, no ImGui types, no clock:
// plain values with the defaults that docs/presets.md documents.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace sp {

using Vec2 = std::array<float, 2>;
using Vec3 = std::array<float, 3>;
using Vec4 = std::array<float, 4>;

enum class Projection { Perspective, Orthographic };
enum class ShadingModel { Flat, Gouraud, Phong, Custom };
enum class DebugView { Shaded, Normals, Depth, Uv, MipLevels, Tangents };
// The GL filter and wrap names, in the order of the preset's strings.
enum class TextureFilter {
    Nearest, Linear, NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear, LinearMipmapLinear
};
enum class WrapMode { Repeat, MirroredRepeat, ClampToEdge, ClampToBorder };
enum class ParallaxMode { Off, Offset, Steep, Occlusion };

struct CameraSettings {
    Projection projection = Projection::Perspective;
    Vec3 position{0.0f, 0.0f, 3.0f};
    Vec3 target{0.0f, 0.0f, 0.0f};
    Vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y = 50.0f;         // vertical field of view, degrees
    float near = 0.1f;
    float far = 100.0f;
    float ortho_height = 4.0f;   // world height visible in orthographic mode
};

struct MeshSettings {
    std::string source = "sphere";  // a built-in name or a model file path
    int resolution = 64;            // grid size of the parametric built-ins
    bool fit = false;               // centre and scale into the unit sphere
    bool fit_given = false;         // whether the preset said `fit` (else: true for files, false for built-ins)
};

struct TransformSettings {
    Vec3 translate{0.0f, 0.0f, 0.0f};
    Vec3 rotate{0.0f, 0.0f, 0.0f};  // XYZ Euler angles, degrees
    Vec3 scale{1.0f, 1.0f, 1.0f};
};

struct MaterialSettings {
    Vec3 color{0.8f, 0.5f, 0.3f};   // C_o
    float ambient = 0.1f;           // alpha_a
    float diffuse = 0.7f;           // alpha_d
    float specular = 0.5f;          // alpha_s
    float shininess = 64.0f;        // s_exp
    bool use_vertex_color = false;  // C_o from the mesh's vertex colours
};

struct ShadingSettings {
    ShadingModel model = ShadingModel::Phong;
    std::string vertex;             // custom model: vertex shader, relative to the preset
    std::string fragment;           // custom model: fragment shader, relative to the preset
    int toon_levels = 0;            // 0 = off, else N >= 2: C = floor(C N) / N
    bool cull_backfaces = true;
    bool wireframe = false;
};

struct Light {
    Vec3 position{2.0f, 2.0f, 3.0f};
    Vec3 color{1.0f, 1.0f, 1.0f};     // C_l
    float attenuation_distance = 0.0f; // d_att; 0 = no attenuation
    bool enabled = true;
};

inline constexpr int kMaxLights = 8;

struct FogSettings {
    bool enabled = false;
    Vec3 color{0.6f, 0.6f, 0.65f};  // C_fog
    float distance = 10.0f;         // d_fog
};

struct BackgroundSettings {
    Vec3 color{0.1f, 0.1f, 0.12f};
};

struct OutputSettings {
    int width = 1280;
    int height = 720;
    int msaa = 0;  // samples; 0 = off
};

// [texture]: the images and how they are sampled. A slot holds a built-in
// name (see isBuiltinTexture), a file path relative to the preset (then to
// assets/), or "" for none. One sampler state serves every 2D slot.
struct TextureSettings {
    std::string diffuse;   // C_o = texture colour x material.color
    std::string normal;    // tangent-space normal map ([normal_map] enables it)
    std::string height;    // height map for [parallax], 1 = top
    std::string specular;  // scales alpha_s
    TextureFilter mag_filter = TextureFilter::Linear;
    TextureFilter min_filter = TextureFilter::LinearMipmapLinear;
    bool mipmaps = true;         // glGenerateMipmap; false: only level 0 exists
    float lod_bias = 0.0f;
    float min_lod = -1000.0f;    // GL's defaults: no clamp
    float max_lod = 1000.0f;
    float anisotropy = 1.0f;     // 1 = off
    WrapMode wrap_s = WrapMode::Repeat;
    WrapMode wrap_t = WrapMode::Repeat;
    Vec4 border_color{0.0f, 0.0f, 0.0f, 1.0f};
    Vec2 uv_scale{1.0f, 1.0f};   // uv' = uv * uv_scale + uv_offset
    Vec2 uv_offset{0.0f, 0.0f};
};

struct NormalMapSettings {
    bool enabled = false;
    float strength = 1.0f;  // scales the tangent-space x and y of the map's normal
};

struct ParallaxSettings {
    ParallaxMode mode = ParallaxMode::Off;
    int steps = 16;              // layers of steep and occlusion parallax
    float height_scale = 0.05f;  // h * height_scale is the depth in UV units
};

struct SkyboxSettings {
    std::string source;  // "" none, "gradient", or a folder with px/nx/py/ny/pz/nz images
};

struct EnvironmentSettings {
    float reflect = 0.0f;  // C = (1 - k) C + k sky(reflect(-V, N))
};

struct DebugSettings {
    DebugView view = DebugView::Shaded;
};

// The value of one custom-shader uniform, as the preset's [uniforms] gives it:
// one to four numbers (a bool is 0 or 1). Its GLSL type comes from the shader.
struct UniformValue {
    std::vector<double> values;
    bool is_bool = false;

    bool operator==(const UniformValue&) const = default;
};

struct Scene {
    std::string title;
    std::string description;
    CameraSettings camera;
    MeshSettings mesh;
    TransformSettings transform;
    MaterialSettings material;
    ShadingSettings shading;
    std::vector<Light> lights{Light{}};  // a preset that lists lights replaces this
    FogSettings fog;
    BackgroundSettings background;
    OutputSettings output;
    DebugSettings debug;
    TextureSettings texture;
    NormalMapSettings normal_map;
    ParallaxSettings parallax;
    SkyboxSettings skybox;
    EnvironmentSettings environment;
    std::map<std::string, UniformValue> uniforms;  // custom shaders' own uniforms, by name
};

// Whether a mesh source names a built-in rather than a file.
bool isBuiltinMesh(const std::string& source);
// Whether a texture slot names a built-in (checker, uv_grid, bricks, noise).
bool isBuiltinTexture(const std::string& source);
// Whether a min filter reads mip levels.
bool usesMipmaps(TextureFilter f);
// The effective `fit`: as given, else true for files and false for built-ins.
bool effectiveFit(const MeshSettings& mesh);

// Names used in presets, the UI and messages.
const char* toString(Projection p);
const char* toString(ShadingModel m);
const char* toString(DebugView v);
const char* toString(TextureFilter f);
const char* toString(WrapMode w);
const char* toString(ParallaxMode m);

}  // namespace sp
