// The one scene state of Shader Playground.
//
// Presets load into it and save from it (preset.h), the UI edits it, and the
// renderer only reads it. It holds no GL handles, no ImGui types, no clock:
// plain values with the defaults that docs/presets.md documents.
#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sp {

using Vec2 = std::array<float, 2>;
using Vec3 = std::array<float, 3>;
using Vec4 = std::array<float, 4>;

// Every enum's preset names, UI labels and GLSL #defines come from its
// declaration in scene/schema.cpp (one place); the underlying type is int so
// that the schema can read and write any of them.
enum class Projection : int { Perspective, Orthographic };
enum class ShadingModel : int { Flat, Gouraud, Phong, Custom };
// What toon shading quantizes: the lit colour per channel (the course notes' formula), or the
// diffuse factor (n . u_l)+ before it colours anything (the usual cel bands).
enum class ToonTarget : int { Color, Diffuse };
// Ambient, Diffuse, Specular: one Phong term alone, summed over the lights; LightN: light N's
// ambient + diffuse + specular (N indexes `lights` as the preset lists them).
enum class DebugView : int {
    Shaded, Normals, Depth, Uv, MipLevels, Tangents, DepthBuffer, Ambient, Diffuse, Specular,
    Light0, Light1, Light2, Light3, Light4, Light5, Light6, Light7
};
// The light a DebugView::LightN shows (N), or -1 for the other views.
inline int debugViewLight(DebugView v) {
    return int(v) >= int(DebugView::Light0) ? int(v) - int(DebugView::Light0) : -1;
}
// Whether the view shows Phong terms (no environment, toon or fog on them).
inline bool isTermView(DebugView v) { return int(v) >= int(DebugView::Ambient); }
// The GL filter and wrap names, in the order of the preset's strings.
enum class TextureFilter : int {
    Nearest, Linear, NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear, LinearMipmapLinear
};
enum class WrapMode : int { Repeat, MirroredRepeat, ClampToEdge, ClampToBorder };
enum class ParallaxMode : int { Off, Offset, Steep, Occlusion };
// glDepthFunc: the fragment passes when `z_fragment FUNC z_buffer`.
enum class DepthFunc : int { Less, LEqual, Greater, GEqual, Equal, NotEqual, Always, Never };
// Where vertex normals come from: the file (a built-in's analytic normals; a
// file without normals gets "smooth"), n_i = sum n_t / |sum n_t| over the
// triangles using vertex index i, or one normal per triangle.
enum class MeshNormals : int { File, Smooth, Flat };
// Whose materials a model file is drawn with: its own (one part per material
// of the file, each key the preset sets winning over the file's), or the
// preset's [material] and [texture] for the whole mesh.
enum class MeshMaterials : int { File, Preset };
using IVec3 = std::array<int, 3>;

struct CameraSettings {
    Projection projection = Projection::Perspective;
    Vec3 position{0.0f, 0.0f, 3.0f};
    Vec3 target{0.0f, 0.0f, 0.0f};
    Vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y = 50.0f;         // vertical field of view, degrees
    float near = 0.1f;
    float far = 100.0f;
    float ortho_height = 4.0f;   // world height visible in orthographic mode

    bool operator==(const CameraSettings&) const = default;
};

struct MeshSettings {
    std::string source = "sphere";  // a built-in name or a model file path
    int resolution = 64;            // grid size of the parametric built-ins
    bool fit = false;               // centre and scale into the unit sphere
    bool fit_given = false;         // whether the preset said `fit` (else: true for files, false for built-ins)
    MeshNormals normals = MeshNormals::File;
    bool weld = false;              // merge vertices of equal position before normals are computed
    MeshMaterials materials = MeshMaterials::File;

    bool operator==(const MeshSettings&) const = default;
};

struct TransformSettings {
    Vec3 translate{0.0f, 0.0f, 0.0f};
    Vec3 rotate{0.0f, 0.0f, 0.0f};  // XYZ Euler angles, degrees
    Vec3 scale{1.0f, 1.0f, 1.0f};
    bool operator==(const TransformSettings&) const = default;
};

struct MaterialSettings {
    Vec3 color{0.8f, 0.5f, 0.3f};   // C_o
    float ambient = 0.1f;           // alpha_a
    float diffuse = 0.7f;           // alpha_d
    float specular = 0.5f;          // alpha_s
    float shininess = 64.0f;        // s_exp
    bool use_vertex_color = false;  // C_o from the mesh's vertex colours
    bool operator==(const MaterialSettings&) const = default;
};

struct ShadingSettings {
    ShadingModel model = ShadingModel::Phong;
    std::string vertex;             // custom model: vertex shader, relative to the preset
    std::string fragment;           // custom model: fragment shader, relative to the preset
    int toon_levels = 0;            // 0 = off, else N >= 2: C = floor(C N) / N
    ToonTarget toon_target = ToonTarget::Color;
    bool cull_backfaces = true;
    bool wireframe = false;
    bool operator==(const ShadingSettings&) const = default;
};

struct Light {
    Vec3 position{2.0f, 2.0f, 3.0f};
    Vec3 color{1.0f, 1.0f, 1.0f};     // C_l
    float attenuation_distance = 0.0f; // d_att; 0 = no attenuation
    bool enabled = true;
    bool operator==(const Light&) const = default;
};

inline constexpr int kMaxLights = 8;

struct FogSettings {
    bool enabled = false;
    Vec3 color{0.6f, 0.6f, 0.65f};  // C_fog
    float distance = 10.0f;         // d_fog
    bool operator==(const FogSettings&) const = default;
};

struct BackgroundSettings {
    Vec3 color{0.1f, 0.1f, 0.12f};
    bool operator==(const BackgroundSettings&) const = default;
};

struct OutputSettings {
    int width = 1280;
    int height = 720;
    int msaa = 0;  // samples; 0 = off
    bool operator==(const OutputSettings&) const = default;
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
    bool operator==(const TextureSettings&) const = default;
};

struct NormalMapSettings {
    bool enabled = false;
    float strength = 1.0f;  // scales the tangent-space x and y of the map's normal
    bool operator==(const NormalMapSettings&) const = default;
};

struct ParallaxSettings {
    ParallaxMode mode = ParallaxMode::Off;
    int steps = 16;              // layers of steep and occlusion parallax
    float height_scale = 0.05f;  // h * height_scale is the depth in UV units
    bool operator==(const ParallaxSettings&) const = default;
};

struct SkyboxSettings {
    std::string source;  // "" none, "gradient", or a folder with px/nx/py/ny/pz/nz images
    bool operator==(const SkyboxSettings&) const = default;
};

struct EnvironmentSettings {
    float reflect = 0.0f;  // C = (1 - k) C + k sky(reflect(-V, N))
    bool operator==(const EnvironmentSettings&) const = default;
};

// [compare]: the scene twice, the right-hand side with some keys changed (the window's split view,
// C toggles it; headless renders it as --split does).
enum class CompareMode : int { Split, SideBySide };
struct CompareSettings {
    CompareMode mode = CompareMode::Split;  // halves of one view, or two whole views next to each other
    float divider = 0.5f;                   // where the halves meet, as a share of the width
    // The right-hand side's keys: a dotted key path and its value as TOML text ("\"gouraud\"", "[1, 0, 0]").
    std::vector<std::pair<std::string, std::string>> right;
    bool operator==(const CompareSettings&) const = default;
};

struct DebugSettings {
    DebugView view = DebugView::Shaded;
    bool show_lights = false;  // a small marker in each light's colour at its position
    float normal_lines = 0.0f; // each vertex normal drawn as a segment this long (world units); 0 = off
    int magnify = 0;           // the window's magnifier: an inset under the cursor, each pixel magnify x magnify; 0 = off
    bool axes = false;         // the world axes at the origin (render/gizmos.h)
    bool light_lines = false;  // a line from each enabled light to the selected object
    bool observer = false;     // an inset: the scene and the camera's frustum, from a second camera
    bool show_backfaces = false;                 // back faces drawn flat in backface_color
    Vec3 backface_color{1.0f, 0.0f, 1.0f};
    bool operator==(const DebugSettings&) const = default;
};

// The value of one custom-shader uniform, as the preset's [uniforms] gives it:
// one to four numbers (a bool is 0 or 1). Its GLSL type comes from the shader.
struct UniformValue {
    std::vector<double> values;
    bool is_bool = false;

    bool operator==(const UniformValue&) const = default;
};

// [depth]: the z-buffer test. A fragment is kept when `z FUNC z_buffer`
// holds (with test = false every fragment is kept, and the draw order decides),
// and its z is stored when `write` is on.
struct DepthSettings {
    bool test = true;
    bool write = true;
    DepthFunc func = DepthFunc::Less;

    bool operator==(const DepthSettings&) const = default;
};

// [objects.instances]: copies of the object on a grid, offset by i * spacing
// and centred on the object, drawn with one instanced draw call.
struct InstanceSettings {
    IVec3 count{1, 1, 1};
    Vec3 spacing{1.0f, 1.0f, 1.0f};

    int total() const { return count[0] * count[1] * count[2]; }
    bool operator==(const InstanceSettings&) const = default;
};

inline constexpr int kMaxInstances = 1 << 20;

// [animation]: what moves over time, for frame sequences, video and the
// window's playback (scene/animation.h applies it). Frame k is at
// t = k / fps; duration 0 means the preset has no animation.
enum class CameraTrack : int { None, Turntable };

struct LightTrack {  // [animation] light = { index = 0, orbit = true, turns = 1 }
    int index = 0;
    bool orbit = false;  // the light circles the camera's target about the up axis
    float turns = 1.0f;  // whole circles over `duration`
    bool operator==(const LightTrack&) const = default;
};

struct ObjectTrack {  // [animation] objects.N.rotate_per_second = [x, y, z]
    Vec3 rotate_per_second{0.0f, 0.0f, 0.0f};  // degrees per second added to transform.rotate
    bool operator==(const ObjectTrack&) const = default;
};

struct AnimationSettings {
    float duration = 0.0f;  // seconds; 0 = no animation
    float fps = 60.0f;
    CameraTrack camera = CameraTrack::None;
    float turns = 1.0f;     // the turntable's whole turns over `duration`
    bool time = true;       // the custom shaders' `time` uniform runs (t = frame / fps); false holds it at 0
    LightTrack light;
    std::map<int, ObjectTrack> objects;  // by object index
    bool operator==(const AnimationSettings&) const = default;
};

// Scene-wide settings that one object may override key by key
// ([objects.shading], [objects.depth]): `keys` lists those it sets; the
// others of `values` keep their defaults and mean "as the scene says".
template <class Settings>
struct ObjectOverride {
    Settings values;
    std::vector<std::string> keys;  // sorted

    bool has(const std::string& key) const {
        for (const auto& k : keys)
            if (k == key) return true;
        return false;
    }
    bool operator==(const ObjectOverride&) const = default;
};

// One [[objects]] entry: a mesh with its own transform, material and textures.
struct SceneObject {
    std::string name;      // unique in the scene when given; addresses it in --set
    bool visible = true;
    MeshSettings mesh;
    TransformSettings transform;
    MaterialSettings material;
    TextureSettings texture;
    NormalMapSettings normal_map;
    ParallaxSettings parallax;
    InstanceSettings instances;
    ObjectOverride<ShadingSettings> shading;  // model, toon_levels, wireframe, cull_backfaces
    ObjectOverride<DepthSettings> depth;
    // The [material], [texture] and [normal_map] keys the preset itself sets
    // ("material.color", sorted): over a model file's own materials they win;
    // the others come from the file. The UI and --set add the keys they edit.
    std::vector<std::string> preset_keys;

    bool presetSets(const std::string& key) const;
    void markPresetKey(const std::string& key);
    bool operator==(const SceneObject&) const = default;
};

inline constexpr int kMaxObjects = 256;

struct Scene {
    std::string title;
    std::string description;
    std::string look_at;  // one line: where to look in the picture (the Info panel, the lessons)
    CameraSettings camera;
    ShadingSettings shading;             // the default of every object
    std::vector<Light> lights{Light{}};  // a preset that lists lights replaces this
    FogSettings fog;
    BackgroundSettings background;
    OutputSettings output;
    DebugSettings debug;
    SkyboxSettings skybox;
    EnvironmentSettings environment;
    DepthSettings depth;
    CompareSettings compare;
    AnimationSettings animation;
    // Drawn in this order. A preset without [[objects]] is one object made of
    // the top-level [mesh], [transform], [material], [texture], [normal_map]
    // and [parallax].
    std::vector<SceneObject> objects{SceneObject{}};
    std::map<std::string, UniformValue> uniforms;  // custom shaders' own uniforms, by name

    bool operator==(const Scene&) const = default;
};

// An object's shading and depth: the scene's, with the keys it overrides.
ShadingSettings effectiveShading(const Scene& scene, const SceneObject& object);
DepthSettings effectiveDepth(const Scene& scene, const SceneObject& object);
// "floor", or "objects.3" for an object without a name.
std::string objectLabel(const SceneObject& object, size_t index);

// Whether a mesh source names a built-in rather than a file.
// Whether the scene is one object that saves in the form of a preset without
// [[objects]] (its tables at the top level): no name, visible, no instances,
// no overrides.
bool savesAsTopLevelObject(const Scene& scene);
// The key path of object `index`'s keys in messages: "" for a scene saved
// without [[objects]] ("mesh.source"), else "objects.INDEX." . Here, not in the
// TOML front end (preset.h), because the renderer names keys in its messages too.
std::string objectKeyPrefix(const Scene& scene, size_t index);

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
const char* toString(DepthFunc f);
const char* toString(MeshNormals n);
const char* toString(MeshMaterials m);
const char* toString(CameraTrack c);

}  // namespace sp
