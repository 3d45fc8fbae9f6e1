#include "scene/schema.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sp::schema {

std::string formatFloat(double v) {
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, float(v));
    return std::string(buf, res.ptr);
}

std::string NumberRange::text() const {
    return std::string(lo_open ? "(" : "[") + formatFloat(lo) + ", " + formatFloat(hi) + (hi_open ? ")" : "]");
}

const char* EnumSpec::nameOf(int value) const {
    for (const auto& [name, v] : values)
        if (v == value) return name.c_str();
    return "";
}

std::optional<int> EnumSpec::valueOf(std::string_view name) const {
    for (const auto& [n, v] : values)
        if (n == name) return v;
    return std::nullopt;
}

std::string EnumSpec::choices() const {
    std::string s;
    for (size_t i = 0; i < values.size(); ++i) s += std::string(i ? ", \"" : "\"") + values[i].first + "\"";
    return s;
}

std::string EnumSpec::defineOf(int value) const {
    std::string n = define + "_" + nameOf(value);
    for (char& c : n) c = char(std::toupper(static_cast<unsigned char>(c)));
    return n;
}

std::vector<std::string> EnumSpec::defines(int value) const {
    std::vector<std::string> out;
    for (const auto& [name, v] : values) out.push_back("#define " + defineOf(v) + " " + std::to_string(v));
    out.push_back("#define " + define + " " + defineOf(value));
    return out;
}

std::string KeySpec::typeText() const {
    switch (type) {
        case KeyType::Bool: return "bool";
        case KeyType::Int: return "int";
        case KeyType::Float: return "float";
        case KeyType::String: return "string";
        case KeyType::Vec2: return "vec2";
        case KeyType::Vec3: return colour ? "colour" : "vec3";
        case KeyType::Vec4: return rgb_or_rgba ? "colour (RGB or RGBA)" : "vec4";
        case KeyType::IVec3: return "int vec3";
        case KeyType::Enum: {
            std::string s;
            for (size_t i = 0; i < enums->values.size(); ++i) s += (i ? " \\| \"" : "\"") + enums->values[i].first + "\"";
            return s;
        }
    }
    return "";
}

namespace {
template <class Array>
std::string arrayText(const Array& a) {
    std::string s = "[";
    for (size_t i = 0; i < a.size(); ++i) {
        if (i) s += ", ";
        if constexpr (std::is_same_v<typename Array::value_type, int>) s += std::to_string(a[i]);
        else s += formatFloat(a[i]);
    }
    return s + "]";
}
}  // namespace

std::string KeySpec::valueText(const void* s) const {
    switch (type) {
        case KeyType::Bool: return at<bool>(s) ? "true" : "false";
        case KeyType::Int: return std::to_string(at<int>(s));
        case KeyType::Float: return formatFloat(at<float>(s));
        case KeyType::String: return "\"" + at<std::string>(s) + "\"";
        case KeyType::Vec2: return arrayText(at<Vec2>(s));
        case KeyType::Vec3: return arrayText(at<Vec3>(s));
        case KeyType::Vec4: return arrayText(at<Vec4>(s));
        case KeyType::IVec3: return arrayText(at<IVec3>(s));
        case KeyType::Enum: return std::string("\"") + enums->nameOf(enumValue(s)) + "\"";
    }
    return "";
}

void KeySpec::copy(const void* from, void* to) const {
    switch (type) {
        case KeyType::Bool: at<bool>(to) = at<bool>(from); break;
        case KeyType::Int: at<int>(to) = at<int>(from); break;
        case KeyType::Float: at<float>(to) = at<float>(from); break;
        case KeyType::String: at<std::string>(to) = at<std::string>(from); break;
        case KeyType::Vec2: at<Vec2>(to) = at<Vec2>(from); break;
        case KeyType::Vec3: at<Vec3>(to) = at<Vec3>(from); break;
        case KeyType::Vec4: at<Vec4>(to) = at<Vec4>(from); break;
        case KeyType::IVec3: at<IVec3>(to) = at<IVec3>(from); break;
        case KeyType::Enum: setEnumValue(to, enumValue(from)); break;
    }
    if (given_offset && given(from)) setGiven(to);
}

const KeySpec* SectionSpec::find(std::string_view key) const {
    for (const KeySpec& k : keys)
        if (k.name == key) return &k;
    return nullptr;
}

namespace {

constexpr double kHuge = 1e6;  // bound on coordinates: beyond it a scene is surely a typo
const NumberRange kUnit{0.0, 1.0};
const NumberRange kCoordinate{-kHuge, kHuge};
const NumberRange kPositive{0.0, kHuge, true, false};

float length3(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Declares the keys of one section struct S, in the order the preset lists them.
template <class S>
class Builder {
public:
    Builder(SectionSpec& spec, std::string name, std::string title, std::string doc) : spec_(spec) {
        spec_.name = std::move(name);
        spec_.title = std::move(title);
        spec_.doc = std::move(doc);
        spec_.defaults = std::make_shared<S>();
        spec_.clone = [](const void* from) -> std::shared_ptr<void> { return std::make_shared<S>(*static_cast<const S*>(from)); };
        spec_.assign = [](void* to, const void* from) { *static_cast<S*>(to) = *static_cast<const S*>(from); };
    }

    template <class T>
    static size_t offsetOf(T S::*member) {
        static const S probe{};
        return size_t(reinterpret_cast<const char*>(&(probe.*member)) - reinterpret_cast<const char*>(&probe));
    }

    Builder& boolean(const char* name, bool S::*m, const char* doc) { return add(name, KeyType::Bool, offsetOf(m), {}, doc); }
    Builder& integer(const char* name, int S::*m, NumberRange r, const char* doc, const char* unit = "") {
        return add(name, KeyType::Int, offsetOf(m), r, doc, unit);
    }
    Builder& number(const char* name, float S::*m, NumberRange r, const char* doc, const char* unit = "") {
        return add(name, KeyType::Float, offsetOf(m), r, doc, unit);
    }
    Builder& text(const char* name, std::string S::*m, const char* doc) {
        return add(name, KeyType::String, offsetOf(m), {}, doc);
    }
    Builder& vec2(const char* name, Vec2 S::*m, NumberRange r, const char* doc, const char* unit = "") {
        return add(name, KeyType::Vec2, offsetOf(m), r, doc, unit);
    }
    Builder& vec3(const char* name, Vec3 S::*m, NumberRange r, const char* doc, const char* unit = "") {
        return add(name, KeyType::Vec3, offsetOf(m), r, doc, unit);
    }
    Builder& colour3(const char* name, Vec3 S::*m, NumberRange r, const char* doc) {
        add(name, KeyType::Vec3, offsetOf(m), r, doc);
        spec_.keys.back().colour = true;
        return *this;
    }
    Builder& vec4(const char* name, Vec4 S::*m, NumberRange r, const char* doc) {
        return add(name, KeyType::Vec4, offsetOf(m), r, doc);
    }
    Builder& ivec3(const char* name, IVec3 S::*m, NumberRange r, const char* doc) {
        return add(name, KeyType::IVec3, offsetOf(m), r, doc);
    }
    template <class E>
    Builder& choice(const char* name, E S::*m, const EnumSpec& e, const char* doc) {
        static_assert(sizeof(E) == sizeof(int));
        add(name, KeyType::Enum, offsetOf(m), {}, doc);
        spec_.keys.back().enums = &e;
        return *this;
    }
    KeySpec& last() { return spec_.keys.back(); }
    Builder& overridable() {
        last().object_override = true;
        return *this;
    }
    Builder& notes(const char* md) {
        spec_.notes = md;
        return *this;
    }
    Builder& check(std::function<std::optional<KeyProblem>(const S&)> fn) {
        spec_.check = [fn](const void* s) { return fn(*static_cast<const S*>(s)); };
        return *this;
    }

private:
    Builder& add(const char* name, KeyType type, size_t offset, NumberRange r, const char* doc, const char* unit = "") {
        KeySpec k;
        k.name = name;
        k.type = type;
        k.offset = offset;
        k.range = r;
        k.doc = doc;
        k.unit = unit;
        spec_.keys.push_back(std::move(k));
        return *this;
    }
    SectionSpec& spec_;
};

void declareEnums(Schema& s) {
    s.projections = {"PROJECTION", {{"perspective", int(Projection::Perspective)}, {"orthographic", int(Projection::Orthographic)}}};
    s.shading_models = {"SHADING_MODEL",
                        {{"flat", int(ShadingModel::Flat)},
                         {"gouraud", int(ShadingModel::Gouraud)},
                         {"phong", int(ShadingModel::Phong)},
                         {"custom", int(ShadingModel::Custom)}}};
    s.debug_views = {"DEBUG_VIEW",
                     {{"shaded", int(DebugView::Shaded)},
                      {"normals", int(DebugView::Normals)},
                      {"depth", int(DebugView::Depth)},
                      {"uv", int(DebugView::Uv)},
                      {"mip_levels", int(DebugView::MipLevels)},
                      {"tangents", int(DebugView::Tangents)},
                      {"depth_buffer", int(DebugView::DepthBuffer)},
                      {"ambient", int(DebugView::Ambient)},
                      {"diffuse", int(DebugView::Diffuse)},
                      {"specular", int(DebugView::Specular)},
                      {"light_0", int(DebugView::Light0)},
                      {"light_1", int(DebugView::Light1)},
                      {"light_2", int(DebugView::Light2)},
                      {"light_3", int(DebugView::Light3)},
                      {"light_4", int(DebugView::Light4)},
                      {"light_5", int(DebugView::Light5)},
                      {"light_6", int(DebugView::Light6)},
                      {"light_7", int(DebugView::Light7)}}};
    s.mag_filters = {"", {{"nearest", int(TextureFilter::Nearest)}, {"linear", int(TextureFilter::Linear)}}};
    s.min_filters = {"",
                     {{"nearest", int(TextureFilter::Nearest)},
                      {"linear", int(TextureFilter::Linear)},
                      {"nearest_mipmap_nearest", int(TextureFilter::NearestMipmapNearest)},
                      {"linear_mipmap_nearest", int(TextureFilter::LinearMipmapNearest)},
                      {"nearest_mipmap_linear", int(TextureFilter::NearestMipmapLinear)},
                      {"linear_mipmap_linear", int(TextureFilter::LinearMipmapLinear)}}};
    s.wrap_modes = {"WRAP",
                    {{"repeat", int(WrapMode::Repeat)},
                     {"mirrored_repeat", int(WrapMode::MirroredRepeat)},
                     {"clamp_to_edge", int(WrapMode::ClampToEdge)},
                     {"clamp_to_border", int(WrapMode::ClampToBorder)}}};
    s.parallax_modes = {"PARALLAX_MODE",
                        {{"off", int(ParallaxMode::Off)},
                         {"offset", int(ParallaxMode::Offset)},
                         {"steep", int(ParallaxMode::Steep)},
                         {"occlusion", int(ParallaxMode::Occlusion)}}};
    s.depth_funcs = {"",
                     {{"less", int(DepthFunc::Less)},
                      {"lequal", int(DepthFunc::LEqual)},
                      {"greater", int(DepthFunc::Greater)},
                      {"gequal", int(DepthFunc::GEqual)},
                      {"equal", int(DepthFunc::Equal)},
                      {"notequal", int(DepthFunc::NotEqual)},
                      {"always", int(DepthFunc::Always)},
                      {"never", int(DepthFunc::Never)}}};
    s.mesh_materials = {"", {{"file", int(MeshMaterials::File)}, {"preset", int(MeshMaterials::Preset)}}};
    s.toon_targets = {"TOON_TARGET", {{"color", int(ToonTarget::Color)}, {"diffuse", int(ToonTarget::Diffuse)}}};
    s.camera_tracks = {"", {{"none", int(CameraTrack::None)}, {"turntable", int(CameraTrack::Turntable)}}};
    s.compare_modes = {"", {{"split", int(CompareMode::Split)}, {"side_by_side", int(CompareMode::SideBySide)}}};
    s.mesh_normals = {"", {{"file", int(MeshNormals::File)}, {"smooth", int(MeshNormals::Smooth)}, {"flat", int(MeshNormals::Flat)}}};
}

void declareSceneTables(Schema& s) {
    Builder<Scene>(s.top, "", "Top level", "")
        .text("title", &Scene::title, "shown to the learner")
        .text("description", &Scene::description, "shown to the learner: what the preset shows, its formula, what to look at")
        .text("look_at", &Scene::look_at, "one line shown under the description: where in the picture the effect is");

    Builder<CameraSettings>(s.camera, "camera", "[camera]", "")
        .choice("projection", &CameraSettings::projection, s.projections,
                "perspective: the OpenGL frustum matrix; orthographic: glm::ortho of half-height ortho_height / 2")
        .vec3("position", &CameraSettings::position, kCoordinate, "eye position p_eye", "world units")
        .vec3("target", &CameraSettings::target, kCoordinate, "point looked at; must differ from `position`", "world units")
        .vec3("up", &CameraSettings::up, kCoordinate,
              "View = look-at(position, target, up); not zero, not parallel to the view direction")
        .number("fov_y", &CameraSettings::fov_y, NumberRange{0.0, 180.0, true, true}, "vertical field of view", "degrees")
        .number("near", &CameraSettings::near, kPositive, "near plane distance n: z_ndc = -1 there", "world units")
        .number("far", &CameraSettings::far, kPositive, "far plane distance f (> near): z_ndc = +1 there", "world units")
        .number("ortho_height", &CameraSettings::ortho_height, kPositive, "world height visible in orthographic mode",
                "world units")
        .notes("Projection is the standard OpenGL perspective matrix (or `glm::ortho` with\n"
               "half-height `ortho_height / 2`) with aspect = width / height. In perspective,\n"
               "z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) z_eye) for the eye distance z_eye: the\n"
               "depth buffer stores d = (z_ndc + 1) / 2, so most of its precision lies near `near`.")
        .check([](const CameraSettings& c) -> std::optional<KeyProblem> {
            if (c.far <= c.near) return KeyProblem{"far", "must be greater than near (" + formatFloat(c.near) + ")"};
            Vec3 d{c.target[0] - c.position[0], c.target[1] - c.position[1], c.target[2] - c.position[2]};
            if (length3(d) < 1e-6f) return KeyProblem{"target", "must differ from camera.position"};
            Vec3 cr{d[1] * c.up[2] - d[2] * c.up[1], d[2] * c.up[0] - d[0] * c.up[2], d[0] * c.up[1] - d[1] * c.up[0]};
            if (length3(cr) < 1e-6f * length3(d) * std::max(length3(c.up), 1e-30f) || length3(c.up) == 0.0f)
                return KeyProblem{"up", "must not be zero or parallel to the view direction"};
            return std::nullopt;
        });

    Builder<ShadingSettings>(s.shading, "shading", "[shading]",
                             "The default of every object; an object's `[objects.shading]` may override `model`, "
                             "`toon_levels`, `toon_target`, `wireframe` and `cull_backfaces`.")
        .choice("model", &ShadingSettings::model, s.shading_models,
                "where lighting is evaluated: per triangle, per vertex, per fragment; \"custom\": the preset's own "
                "shaders ([custom_shaders.md](custom_shaders.md))")
        .overridable()
        .text("vertex", &ShadingSettings::vertex, "custom model: vertex shader file, relative to the preset")
        .text("fragment", &ShadingSettings::fragment, "custom model: fragment shader file, relative to the preset")
        .integer("toon_levels", &ShadingSettings::toon_levels, NumberRange{0, 256},
                 "0 = off, else N >= 2 levels, of what `toon_target` says")
        .overridable()
        .choice("toon_target", &ShadingSettings::toon_target, s.toon_targets,
                "color: C = floor(C N) / N per channel of the lit colour, before fog (the course notes' formula; an "
                "orange turns into bands of other hues); diffuse: the diffuse factor quantized before it colours, "
                "alpha_d floor((n . u_l)+ N) / N C_l C_o, the usual cel bands (specular and ambient unchanged)")
        .overridable()
        .boolean("cull_backfaces", &ShadingSettings::cull_backfaces, "discard triangles wound clockwise on screen")
        .overridable()
        .boolean("wireframe", &ShadingSettings::wireframe, "draw triangle edges only")
        .overridable()
        .check([](const ShadingSettings& sh) -> std::optional<KeyProblem> {
            if (sh.toon_levels == 1) return KeyProblem{"toon_levels", "must be 0 (off) or at least 2, got 1"};
            if (sh.model == ShadingModel::Custom && (sh.vertex.empty() || sh.fragment.empty()))
                return KeyProblem{sh.vertex.empty() ? "vertex" : "fragment",
                                  "shading.model = \"custom\" needs shading.vertex and shading.fragment (shader files, "
                                  "relative to the preset)"};
            return std::nullopt;
        });
    // The writer leaves empty shader paths out: only a custom model needs them.
    for (auto& k : s.shading.keys)
        if (k.name == "vertex" || k.name == "fragment") k.omit_empty = true;

    Builder<Light>(s.light, "lights", "[[lights]]",
                   "At most 8. A preset without `lights` gets one white light at (2, 2, 3); a\n"
                   "preset that lists lights gets exactly those (`lights = []` means none).")
        .vec3("position", &Light::position, kCoordinate, "p_l, world space", "world units")
        .colour3("color", &Light::color, NumberRange{0.0, 16.0}, "C_l")
        .number("attenuation_distance", &Light::attenuation_distance, NumberRange{0.0, kHuge},
                "d_att; 0 = no attenuation, else C_l (1 - min(\\|p - p_l\\| / d_att, 1))", "world units")
        .boolean("enabled", &Light::enabled, "a disabled light contributes nothing")
        .notes("The colour of a point: C = sum over enabled lights of ( alpha_a C_l C_o +\n"
               "alpha_d (n . u_l)+ C_l C_o + alpha_s (u_r . u_v)+^s_exp C_l ), with\n"
               "u_r = reflect(-u_l, n) and u_v the unit vector to the camera.");

    Builder<FogSettings>(s.fog, "fog", "[fog]", "")
        .boolean("enabled", &FogSettings::enabled, "mix the fog colour in with distance")
        .colour3("color", &FogSettings::color, kUnit, "C_fog")
        .number("distance", &FogSettings::distance, kPositive,
                "d_fog: C_final = (1 - g) C + g C_fog, g = min(\\|p - p_eye\\| / d_fog, 1)", "world units")
        .notes("The background is not fogged: give it the fog colour to make objects vanish into it.");

    Builder<BackgroundSettings>(s.background, "background", "[background]", "")
        .colour3("color", &BackgroundSettings::color, kUnit, "the clear colour");

    Builder<OutputSettings>(s.output, "output", "[output]", "")
        .integer("width", &OutputSettings::width, NumberRange{1, 16384}, "image width (`--width` overrides)", "pixels")
        .integer("height", &OutputSettings::height, NumberRange{1, 16384}, "image height (`--height` overrides)", "pixels")
        .integer("msaa", &OutputSettings::msaa, NumberRange{0, 16},
                 "samples per pixel: 0 (off), 2, 4, 8 or 16. Above the driver's maximum it is lowered, with a warning")
        .check([](const OutputSettings& o) -> std::optional<KeyProblem> {
            if (o.msaa != 0 && o.msaa != 2 && o.msaa != 4 && o.msaa != 8 && o.msaa != 16)
                return KeyProblem{"msaa", "must be 0 (off), 2, 4, 8 or 16 samples, got " + std::to_string(o.msaa)};
            return std::nullopt;
        });

    Builder<DebugSettings>(s.debug, "debug", "[debug]", "")
        .choice("view", &DebugSettings::view, s.debug_views,
                "normals: 0.5 n + 0.5 (world space, after normal mapping); depth: 1 - (z_eye - near) / (far - near) "
                "as grey, near = white; depth_buffer: 1 - d, d = (z_ndc + 1) / 2 the value the depth buffer holds; "
                "uv: (u, v, 0) after `uv_scale`/`uv_offset`, folded into [0,1] by the wrap modes; mip_levels: the "
                "level the sampler reads, as colours (below); tangents: 0.5 T + 0.5; ambient, diffuse, specular: that Phong term "
                "alone, summed over the enabled lights (alpha_a C_l C_o; alpha_d (n . u_l)+ C_l C_o; alpha_s (u_r . u_v)+^s C_l), "
                "as each shading model computes it (per vertex for Gouraud, per face for flat); light_N: light N's ambient + "
                "diffuse + specular (N counts the lights as listed from 0; a disabled light is black). The term views show "
                "the terms themselves: no environment, toon or fog")
        .boolean("show_lights", &DebugSettings::show_lights, "draw a small marker in each enabled light's colour at its position")
        .number("normal_lines", &DebugSettings::normal_lines, NumberRange{0.0, 1e6},
                "every vertex normal of every visible object as a segment from p to p + length n (world space), "
                "coloured 0.5 n + 0.5; 0 = off", "world units")
        .boolean("axes", &DebugSettings::axes,
                 "the world axes from the origin: x red, y green, z blue, each 2 units long (where hidden by a "
                 "surface, drawn faintly through it); G toggles them with light_lines")
        .boolean("light_lines", &DebugSettings::light_lines,
                 "a line in each enabled light's colour from the light to the selected object's origin (headless: "
                 "objects.0): the direction -u_l from the object's centre")
        .boolean("observer", &DebugSettings::observer,
                 "an inset in the view's bottom-right corner (two fifths of its width and height): the scene from a second camera "
                 "beside and above the main one, with the main camera's frustum: the near plane yellow, the far "
                 "plane orange (cut at 1.6 times the camera's distance to its target when it lies beyond, then drawn "
                 "dashed), the edges from the eye white; O toggles it")
        .boolean("show_backfaces", &DebugSettings::show_backfaces,
                 "back faces (gl_FrontFacing false: wound clockwise on screen) drawn unlit in `backface_color`, "
                 "so that a surface seen from behind tells itself apart; only where they are drawn, that is with "
                 "shading.cull_backfaces off")
        .colour3("backface_color", &DebugSettings::backface_color, kUnit, "the colour of back faces with show_backfaces")
        .integer("magnify", &DebugSettings::magnify, NumberRange{0, 16},
                 "the window's magnifier: a 240-pixel inset beside the cursor showing the pixels around it, each "
                 "drawn magnify x magnify with no filtering (for aliasing, mip selection, parallax steps, texel "
                 "filtering); 0 = off, 1 is refused; Z toggles 4. Headless renders ignore it")
        .check([](const DebugSettings& d) -> std::optional<KeyProblem> {
            if (d.magnify == 1) return KeyProblem{"magnify", "must be 0 (off) or at least 2, got 1"};
            return std::nullopt;
        })
        .notes("`mip_levels` samples, with the scene's sampler state, a texture of the\n"
               "diffuse texture's size (256^2 without one) whose every level is one colour:\n"
               "0 red, 1 yellow, 2 green, 3 cyan, 4 blue, 5 magenta, 6 white, 7 grey,\n"
               "8 orange, 9 purple, 10 dark green, 11 and beyond black\n"
               "(`kMipLevelColors` in `app/texture/procedural_textures.h`). Filters that\n"
               "blend levels blend the colours; with `mipmaps = false` it is red everywhere.");

    Builder<SkyboxSettings>(s.skybox, "skybox", "[skybox]", "")
        .text("source", &SkyboxSettings::source,
              "\"\" none, \"gradient\" (built in: blue zenith, pale horizon, brown ground), or a folder (relative to the "
              "preset, then `assets/`) with `px`, `nx`, `py`, `ny`, `pz`, `nz` images (square, one size)")
        .notes("The sky is drawn first, full screen at the far plane with depth writes off,\n"
               "with the view's rotation only, so the scene is always in front of it.");

    Builder<EnvironmentSettings>(s.environment, "environment", "[environment]", "")
        .number("reflect", &EnvironmentSettings::reflect, kUnit,
                "k: C = (1 - k) C + k sky(R), R = reflect(-V, N), after lighting, before toon and fog. Without a skybox "
                "the sky is `background.color`");

    Builder<DepthSettings>(s.depth, "depth", "[depth]",
                           "The z-buffer test, scene-wide; an object's `[objects.depth]` may override any key.")
        .boolean("test", &DepthSettings::test,
                 "keep a fragment only when `z FUNC z_buffer` holds; false: every fragment is kept and the draw order decides")
        .overridable()
        .boolean("write", &DepthSettings::write, "store a kept fragment's z in the depth buffer")
        .overridable()
        .choice("func", &DepthSettings::func, s.depth_funcs, "the comparison of glDepthFunc; the buffer is cleared to 1 (far)")
        .overridable();

    Builder<CompareSettings>(s.compare, "compare", "[compare]",
                             "The scene twice, from the same camera: the left-hand side as the preset says, the "
                             "right-hand side with the keys of `right` changed. The window shows it as a split view "
                             "(C toggles it, the divider drags); headless renders it as `--split` does.")
        .choice("mode", &CompareSettings::mode, s.compare_modes,
                "split: one view, the left half the preset's and the right half the changed scene's, a divider "
                "between; side_by_side: two whole views next to each other (headless: twice the width)")
        .number("divider", &CompareSettings::divider, NumberRange{0.05, 0.95}, "where the halves of a split meet, as a share of the width")
        .notes("`right` is an inline table of key paths, as `--set` takes them, and\n"
               "their values: `right = { \"shading.model\" = \"gouraud\", \"material.shininess\" = 8 }`.\n"
               "Each is checked as `--set` would check it; a label on each side names\n"
               "its value of every key listed.");
}

void declareAnimation(Schema& s) {
    Builder<AnimationSettings>(s.animation, "animation", "[animation]",
                               "What moves over time: frame k is the scene at t = k / fps. `--frames N --out "
                               "frame_%04d.png` writes a numbered sequence, `--frame K` one frame, `--video OUT.mp4` "
                               "a film (through ffmpeg); the window plays it (Space pauses, `,` and `.` step a frame).")
        .number("duration", &AnimationSettings::duration, NumberRange{0.0, 3600.0},
                "length of the animation; 0 = none. A sequence without --frames has round(duration fps) frames",
                "seconds")
        .number("fps", &AnimationSettings::fps, NumberRange{0.0, 240.0, true, false},
                "frames per second: frame k is at t = k / fps (also without an animation, for `time`)", "frames/s")
        .choice("camera", &AnimationSettings::camera, s.camera_tracks,
                "turntable: the camera orbits its target about camera.up, angle = 360 turns t / duration")
        .number("turns", &AnimationSettings::turns, NumberRange{-1000.0, 1000.0}, "the turntable's whole turns over `duration`")
        .boolean("time", &AnimationSettings::time,
                 "custom shaders' `time` uniform is t = frame / fps (true) or held at 0 (false)")
        .notes("Two more tracks are sub-tables of `[animation]`:\n"
               "`light = { index = 0, orbit = true, turns = 1 }` circles light `index` about the\n"
               "camera's target and `camera.up`, angle = 360 turns t / duration (its height along up\n"
               "and its distance stay); `objects.N.rotate_per_second = [x, y, z]` adds\n"
               "(x, y, z) t degrees to object N's `transform.rotate`.");
    s.animation.nested = {"light", "objects"};
    Builder<LightTrack>(s.animation_light, "animation.light", "[animation] light", "")
        .integer("index", &LightTrack::index, NumberRange{0, kMaxLights - 1}, "which of [[lights]] moves")
        .boolean("orbit", &LightTrack::orbit, "the light circles the camera's target about camera.up")
        .number("turns", &LightTrack::turns, NumberRange{-1000.0, 1000.0}, "whole circles over `duration`");
    Builder<ObjectTrack>(s.animation_object, "animation.objects.N", "[animation] objects.N", "")
        .vec3("rotate_per_second", &ObjectTrack::rotate_per_second, NumberRange{-1e5, 1e5},
              "added to objects.N's transform.rotate: rotate + rotate_per_second t", "degrees/s");
}

void declareObjectTables(Schema& s) {
    Builder<SceneObject>(s.object, "objects", "[[objects]]",
                         "Up to 256 objects, drawn in file order. Each holds the keys of `[mesh]`,\n"
                         "`[transform]`, `[material]`, `[texture]`, `[normal_map]` and `[parallax]` as\n"
                         "`[objects.mesh]` and so on, optional `[objects.shading]` and `[objects.depth]`\n"
                         "overrides, and `[objects.instances]`. A preset without `[[objects]]` is one\n"
                         "object made of the top-level tables; mixing the two is an error. `--set`\n"
                         "addresses an object by index or name: `objects.2.material.color`,\n"
                         "`objects.floor.material.color`.")
        .text("name", &SceneObject::name,
              "unique in the scene; not a number (it addresses the object in `--set objects.NAME.key`)")
        .boolean("visible", &SceneObject::visible, "false hides the object");

    Builder<InstanceSettings>(s.instances, "instances", "[objects.instances]",
                              "Copies of the object on a grid, one instanced draw call: copy (i, j, k) is offset by\n"
                              "((i, j, k) - (count - 1) / 2) * spacing in world space, so the grid is centred on the "
                              "object.")
        .ivec3("count", &InstanceSettings::count, NumberRange{1, 1 << 20}, "nx, ny, nz copies (at most 2^20 in all)")
        .vec3("spacing", &InstanceSettings::spacing, kCoordinate, "sx, sy, sz between neighbours", "world units")
        .check([](const InstanceSettings& in) -> std::optional<KeyProblem> {
            if (double(in.count[0]) * in.count[1] * in.count[2] > kMaxInstances)
                return KeyProblem{"count", "at most " + std::to_string(kMaxInstances) + " instances in all"};
            return std::nullopt;
        });

    Builder<MeshSettings>(s.mesh, "mesh", "[mesh]", "")
        .text("source", &MeshSettings::source,
              "a built-in, or a model file path: relative to the preset's folder, then to `assets/`")
        .integer("resolution", &MeshSettings::resolution, NumberRange{3, 1024},
                 "grid size of the parametric built-ins (sphere, plane, torus, cylinder): (res+1)^2 vertices, 2 res^2 "
                 "triangles")
        .boolean("fit", &MeshSettings::fit, "centre the mesh on its bounding box and scale it into the unit sphere")
        .choice("normals", &MeshSettings::normals, s.mesh_normals,
                "file: the file's (a built-in's analytic) normals, \"smooth\" where the file has none; smooth: "
                "n_i = sum n_t / \\|sum n_t\\| over the triangles t using vertex index i; flat: every vertex "
                "duplicated per triangle, n = the triangle's normal")
        .boolean("weld", &MeshSettings::weld,
                 "merge vertices of equal position (keeping the first one's attributes) before normals are computed")
        .choice("materials", &MeshSettings::materials, s.mesh_materials,
                "file: a model file's own materials (OBJ's MTL, glTF's), one part per material, each "
                "`[material]`/`[texture]`/`[normal_map]` key the preset sets winning over the file's; preset: "
                "the preset's for the whole mesh (files without materials, and built-ins, always)")
        .notes("Built-ins, unit-sized at the origin, all with normals and UVs in [0,1]^2:\n"
               "`sphere` (radius 1, u around +Y starting at -Z so the seam is at the back, v\n"
               "from the south pole up), `cube` ([-1,1]^3, 24 vertices, one normal per face),\n"
               "`plane` ([-1,1]^2 in XZ facing +Y), `quad` ([-1,1]^2 in XY facing +Z, two\n"
               "triangles), `triangle` ((-1,-1,0) red, (1,-1,0) green, (0,1,0) blue, facing +Z),\n"
               "`torus` (in XZ, radii 1 and 0.4), `cylinder` (radius 1 around Y, y in [-1,1],\n"
               "with caps).\n\n"
               "OBJ files are read by the playground's own reader (each distinct v/vt/vn corner\n"
               "one vertex, polygons ear-clipped); every other format with assimp (PLY, STL,\n"
               "glTF, FBX, ...), triangulated, with node transforms applied and identical\n"
               "vertices joined (docs/models.md lists what is read of each). Line and point\n"
               "faces, and point clouds, are drawn unlit in the material colour. Faces that\n"
               "reference non-finite vertices are skipped with a warning. A vertex index\n"
               "shared by triangles gets one smooth normal; vertices duplicated in the file\n"
               "(a 24-vertex cube) keep separate normals and so sharp edges unless `weld`.")
        .check([](const MeshSettings& m) -> std::optional<KeyProblem> {
            if (m.source.empty()) return KeyProblem{"source", "must name a built-in or a model file"};
            return std::nullopt;
        });
    s.mesh.keys[2].given_offset = Builder<MeshSettings>::offsetOf(&MeshSettings::fit_given);
    s.mesh.keys[2].default_text = "true for files, false for built-ins";

    Builder<TransformSettings>(s.transform, "transform", "[transform]", "")
        .vec3("translate", &TransformSettings::translate, kCoordinate, "T", "world units")
        .vec3("rotate", &TransformSettings::rotate, NumberRange{-36000.0, 36000.0},
              "R = Rz Ry Rx: about X first, then Y, then Z", "degrees")
        .vec3("scale", &TransformSettings::scale, kCoordinate, "S; no component 0")
        .notes("Model = T R S. Normals are transformed by the inverse transpose of Model.")
        .check([](const TransformSettings& t) -> std::optional<KeyProblem> {
            for (int i = 0; i < 3; ++i)
                if (std::fabs(t.scale[size_t(i)]) < 1e-6f)
                    return KeyProblem{"scale", "element " + std::to_string(i) +
                                                   " must not be zero (the mesh would be flattened)"};
            return std::nullopt;
        });

    Builder<MaterialSettings>(s.material, "material", "[material]", "")
        .colour3("color", &MaterialSettings::color, kUnit, "C_o")
        .number("ambient", &MaterialSettings::ambient, kUnit, "alpha_a")
        .number("diffuse", &MaterialSettings::diffuse, kUnit, "alpha_d")
        .number("specular", &MaterialSettings::specular, kUnit, "alpha_s")
        .number("shininess", &MaterialSettings::shininess, NumberRange{0.0, 10000.0, true, false}, "s_exp")
        .boolean("use_vertex_color", &MaterialSettings::use_vertex_color, "C_o from the mesh's vertex colours");

    Builder<TextureSettings>(s.texture, "texture", "[texture]", "")
        .text("diffuse", &TextureSettings::diffuse, "C_o = texture colour x `material.color` (ambient and diffuse terms)")
        .text("normal", &TextureSettings::normal, "tangent-space normal map; used when `[normal_map] enabled`")
        .text("height", &TextureSettings::height, "height map for `[parallax]` (red channel, 1 = top)")
        .text("specular", &TextureSettings::specular, "its red channel scales alpha_s")
        .choice("mag_filter", &TextureSettings::mag_filter, s.mag_filters, "magnification filter")
        .choice("min_filter", &TextureSettings::min_filter, s.min_filters, "minification filter")
        .boolean("mipmaps", &TextureSettings::mipmaps, "build the mip chain with glGenerateMipmap")
        .number("lod_bias", &TextureSettings::lod_bias, NumberRange{-16.0, 16.0}, "added to the level of detail", "levels")
        .number("min_lod", &TextureSettings::min_lod, NumberRange{-1000.0, 1000.0}, "lowest level of detail", "levels")
        .number("max_lod", &TextureSettings::max_lod, NumberRange{-1000.0, 1000.0},
                "highest level of detail (>= min_lod; equal values force a level)", "levels")
        .number("anisotropy", &TextureSettings::anisotropy, NumberRange{1.0, 16.0},
                "maximum anisotropy; 1 = off. Above the driver's maximum it is lowered, with a warning")
        .choice("wrap_s", &TextureSettings::wrap_s, s.wrap_modes, "wrap mode of u")
        .choice("wrap_t", &TextureSettings::wrap_t, s.wrap_modes, "wrap mode of v")
        .vec4("border_color", &TextureSettings::border_color, kUnit, "what `clamp_to_border` returns; RGB is opaque")
        .vec2("uv_scale", &TextureSettings::uv_scale, NumberRange{-1e4, 1e4}, "uv' = uv * uv_scale + uv_offset, in the vertex shader")
        .vec2("uv_offset", &TextureSettings::uv_offset, NumberRange{-1e4, 1e4}, "uv' = uv * uv_scale + uv_offset")
        .notes("A texture slot holds a built-in name, a file path (relative to the preset's\n"
               "folder, then to `assets/`), or \"\" for none. Built-ins, made at start-up:\n"
               "`checker` (256^2, 8x8 cells, white at the bottom-left), `uv_grid` (512^2,\n"
               "8x8 cells labelled A..H along u and 1..8 along v, so A1 is at (0,0)),\n"
               "`bricks` (512^2: the colour in the diffuse and specular slots, the matching\n"
               "normal map in the normal slot, the height map in the height slot), `noise`\n"
               "(256^2 tileable value noise). Files: PNG (libpng, 16-bit channels cut to 8\n"
               "as they are read), JPEG, TGA, BMP, GIF, PSD, PNM and Radiance HDR (stb_image),\n"
               "at most 16384 texels a side and 64 Mi texels in all, checked from the header\n"
               "before decoding, as is the scene's memory budget (`--scene-memory-limit`,\n"
               "default 1 GiB, for all textures and meshes: width x height x 4 bytes, 8 for\n"
               "HDR, x 4/3 with mipmaps; past it the texture is refused by name). Texel (0,0) is the image's\n"
               "bottom-left. A missing, corrupt or oversized file is an error: the headless\n"
               "program exits 2, the window shows a magenta-black checker in its place and\n"
               "lists the error under Problems. A mipmap `min_filter` with `mipmaps = false`\n"
               "is reported as a warning and left as it is: only level 0 exists\n"
               "(GL_TEXTURE_MAX_LEVEL = 0), so it samples level 0.\n\n"
               "All four slots share one sampler state (filters, LOD, anisotropy, wrap,\n"
               "border). Texture units: 0 diffuse, 1 normal, 2 height, 3 specular, 4 the\n"
               "skybox cube map, 5 the `mip_levels` texture. Objects that name the same\n"
               "file with the same `mipmaps` share one GPU texture.")
        .check([](const TextureSettings& t) -> std::optional<KeyProblem> {
            if (t.max_lod < t.min_lod) return KeyProblem{"max_lod", "must not be below min_lod (" + formatFloat(t.min_lod) + ")"};
            return std::nullopt;
        });
    for (auto& k : s.texture.keys)
        if (k.name == "border_color") k.rgb_or_rgba = true;

    Builder<NormalMapSettings>(s.normal_map, "normal_map", "[normal_map]", "")
        .boolean("enabled", &NormalMapSettings::enabled, "replace the normal with the map's: n = normalize(TBN (2 texel - 1))")
        .number("strength", &NormalMapSettings::strength, NumberRange{0.0, 10.0},
                "scales the map normal's tangent-space x and y")
        .notes("Tangents come from positions and UVs by the 2x2 system of the course, summed\n"
               "over the triangles around each vertex and orthonormalized against the normal\n"
               "with a handedness (`app/geometry/tangent_space.h`), for built-ins and model\n"
               "files alike. Normal mapping and parallax need per-fragment lighting: they\n"
               "apply to the `phong` and `custom` models; `flat` and `gouraud` show the\n"
               "textures and warn that they ignore these.");

    Builder<ParallaxSettings>(s.parallax, "parallax", "[parallax]", "")
        .choice("mode", &ParallaxSettings::mode, s.parallax_modes, "needs a `texture.height`")
        .integer("steps", &ParallaxSettings::steps, NumberRange{1, 256}, "layers of steep and occlusion parallax")
        .number("height_scale", &ParallaxSettings::height_scale, NumberRange{0.0, 1.0},
                "s: depth of the relief in texture coordinates")
        .notes("With V the unit vector to the eye in tangent space and h the height map:\n"
               "offset: uv' = uv + h(uv) s V.xy / V.z. Steep: from height 1 (at\n"
               "uv + s V.xy / V.z) down to height 0 (at uv) in `steps` equal layers, stop at\n"
               "the first layer whose height is at or below h. Occlusion: steep, then the\n"
               "point between the last two layers where the line between them meets the\n"
               "height field.");
}

struct SchemaHolder {
    Schema s;
    SchemaHolder() {
        declareEnums(s);
        declareSceneTables(s);
        declareObjectTables(s);
        declareAnimation(s);
        s.scene_tables = {
            {&s.camera, [](Scene& sc) -> void* { return &sc.camera; }},
            {&s.shading, [](Scene& sc) -> void* { return &sc.shading; }},
            {&s.fog, [](Scene& sc) -> void* { return &sc.fog; }},
            {&s.background, [](Scene& sc) -> void* { return &sc.background; }},
            {&s.output, [](Scene& sc) -> void* { return &sc.output; }},
            {&s.debug, [](Scene& sc) -> void* { return &sc.debug; }},
            {&s.skybox, [](Scene& sc) -> void* { return &sc.skybox; }},
            {&s.environment, [](Scene& sc) -> void* { return &sc.environment; }},
            {&s.depth, [](Scene& sc) -> void* { return &sc.depth; }},
            {&s.animation, [](Scene& sc) -> void* { return &sc.animation; }},
            // Last: the writer puts `right` after its keys (preset.cpp).
            {&s.compare, [](Scene& sc) -> void* { return &sc.compare; }},
        };
        s.object_tables = {
            {&s.mesh, [](SceneObject& o) -> void* { return &o.mesh; }},
            {&s.transform, [](SceneObject& o) -> void* { return &o.transform; }},
            {&s.material, [](SceneObject& o) -> void* { return &o.material; }, true},
            {&s.texture, [](SceneObject& o) -> void* { return &o.texture; }, true},
            {&s.normal_map, [](SceneObject& o) -> void* { return &o.normal_map; }, true},
            {&s.parallax, [](SceneObject& o) -> void* { return &o.parallax; }},
        };
    }
};

// ---------------------------------------------------------------------------
// The Markdown reference.

std::string rangeCell(const KeySpec& k) {
    switch (k.type) {
        case KeyType::Bool: case KeyType::String: case KeyType::Enum: return "";
        case KeyType::Int: {
            std::ostringstream s;
            s << "[" << std::llround(k.range.lo) << ", " << std::llround(k.range.hi) << "]";
            return s.str();
        }
        default: {
            const bool coordinate = k.range.lo == -kHuge && k.range.hi == kHuge && !k.range.lo_open && !k.range.hi_open;
            return coordinate ? "[-1e6, 1e6]" : k.range.text();
        }
    }
}

void sectionMarkdown(std::ostringstream& out, const SectionSpec& spec, const char* heading = "##") {
    out << heading << " " << (spec.name.empty() ? spec.title : "`" + spec.title + "`") << "\n\n";
    if (!spec.doc.empty()) out << spec.doc << "\n\n";
    if (!spec.keys.empty()) {
        out << "| key | type | default | range | unit | meaning |\n| --- | --- | --- | --- | --- | --- |\n";
        for (const KeySpec& k : spec.keys) {
            std::string def = k.given_offset ? k.default_text : k.valueText(spec.defaults.get());
            out << "| `" << k.name << "` | " << k.typeText() << " | " << def << " | " << rangeCell(k) << " | " << k.unit
                << " | " << k.doc << (k.object_override ? " (per object too)" : "") << " |\n";
        }
        out << "\n";
    }
    if (!spec.notes.empty()) out << spec.notes << "\n\n";
}

}  // namespace

const Schema& presetSchema() {
    static const SchemaHolder holder;
    return holder.s;
}

std::string presetReferenceMarkdown() {
    const Schema& s = presetSchema();
    std::ostringstream out;
    out << "<!-- Generated by `playground --print-preset-reference` from app/scene/schema.cpp;"
           " tests/preset_reference_test checks that this file holds it. -->\n\n";
    out << "Every key is optional; an empty file renders the default sphere. Unknown keys,\n"
           "wrong types and values outside the ranges below (NaN and infinities included)\n"
           "are errors reported as `FILE:LINE:COL: key.path: what is wrong`; the headless\n"
           "program exits 2 on them. `--set key.path=VALUE` sets any key from the command\n"
           "line with a TOML value (`lights.1.color=[1,0,0]`, `objects.floor.material.color=[1,0,0]`).\n"
           "Vectors are arrays of numbers (integers are accepted where floats are expected).\n\n";
    sectionMarkdown(out, s.top);
    for (const SceneTable& t : s.scene_tables) {
        sectionMarkdown(out, *t.spec);
        if (t.spec == &s.shading) sectionMarkdown(out, s.light);
    }
    sectionMarkdown(out, s.object);
    sectionMarkdown(out, s.instances, "###");
    out << "### Object tables\n\nThe keys of these tables are an object's: at the top level for a scene of one\n"
           "object, as `[objects.mesh]` and so on under `[[objects]]`.\n\n";
    for (const ObjectTable& t : s.object_tables) sectionMarkdown(out, *t.spec, "###");
    out << "## `[uniforms]`\n\n"
           "Values for a custom shader's own uniforms, by name: a number, a boolean, or an\n"
           "array of 2 to 4 numbers (finite, within [-1e6, 1e6]). The shader decides the\n"
           "type; a value for a uniform the shader does not have is kept and ignored.\n"
           "See [custom_shaders.md](custom_shaders.md).\n";
    return out.str();
}

}  // namespace sp::schema
