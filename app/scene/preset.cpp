#include "scene/preset.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <unordered_map>

#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/bounded_read.h"

namespace sp {

PresetError::PresetError(std::string file_, int line_, int column_, std::string key_,
                         std::string message_, bool from_override_)
    : std::runtime_error([&] {
          std::string s;
          if (from_override_) {
              s = "--set " + key_ + ": " + message_;
          } else {
              // Line 0: about the file as a whole (it cannot be read), not a place in it.
              s = line_ > 0 ? file_ + ":" + std::to_string(line_) + ":" + std::to_string(column_) + ": " : file_ + ": ";
              if (!key_.empty()) s += key_ + ": ";
              s += message_;
          }
          return s;
      }()),
      file(std::move(file_)),
      line(line_),
      column(column_),
      key(std::move(key_)),
      message(std::move(message_)),
      from_override(from_override_) {}

namespace {

// ---------------------------------------------------------------------------
// Where a node came from: the preset file (its source region) or a --set.

struct Context {
    std::string file;
    std::unordered_map<const toml::node*, std::string> override_of;  // node -> --set key
    PresetLocations* locations = nullptr;  // filled with where each key read was, when wanted

    void remember(const toml::node* node, const std::string& key) const {
        if (!locations || !node) return;
        KeyLocation& at = (*locations)[key];
        if (override_of.count(node)) {
            at = KeyLocation{0, 0, true};
        } else {
            at = KeyLocation{int(node->source().begin.line), int(node->source().begin.column), false};
        }
    }

    [[noreturn]] void fail(const toml::node* node, const std::string& key,
                           const std::string& message) const {
        if (node) {
            auto it = override_of.find(node);
            if (it != override_of.end()) throw PresetError("", 0, 0, it->second, message, true);
            const auto& src = node->source();
            throw PresetError(file, static_cast<int>(src.begin.line),
                              static_cast<int>(src.begin.column), key, message, false);
        }
        throw PresetError(file, 1, 1, key, message, false);
    }
};

std::string typeName(toml::node_type t) {
    switch (t) {
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "an array";
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a float";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::date: return "a date";
        case toml::node_type::time: return "a time";
        case toml::node_type::date_time: return "a date-time";
        default: return "nothing";
    }
}

std::string formatNumber(double v) {
    std::ostringstream ss;
    ss << v;
    return ss.str();
}

// A closed or open interval that a number must lie in.
struct Range {
    double lo, hi;
    bool lo_open = false, hi_open = false;

    bool contains(double v) const {
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    std::string text() const {
        return std::string(lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
               (hi_open ? ")" : "]");
    }
};

constexpr double kHuge = 1e6;  // bound on coordinates: beyond it a scene is surely a typo
const Range kUnit{0.0, 1.0};
const Range kCoordinate{-kHuge, kHuge};

// Reads one TOML table into struct fields, remembering which keys it used so
// that whatever is left over is reported as unknown.
class TableReader {
public:
    TableReader(const Context& ctx, const toml::table& table, std::string prefix)
        : ctx_(ctx), table_(table), prefix_(std::move(prefix)) {}

    std::string path(std::string_view key) const {
        return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
    }

    const toml::node* get(std::string_view key) {
        used_.insert(std::string(key));
        const toml::node* n = table_.get(key);
        ctx_.remember(n, path(key));
        return n;
    }

    [[noreturn]] void fail(const toml::node* node, std::string_view key, const std::string& msg) const {
        ctx_.fail(node ? node : &table_, path(key), msg);
    }

    double number(const toml::node* n, std::string_view key, const Range& range) const {
        double v;
        if (auto i = n->as_integer()) v = static_cast<double>(i->get());
        else if (auto f = n->as_floating_point()) v = f->get();
        else fail(n, key, "expected a number, got " + typeName(n->type()));
        if (!std::isfinite(v)) fail(n, key, "must be a finite number, got " + formatNumber(v));
        if (!range.contains(v))
            fail(n, key, "must be in " + range.text() + ", got " + formatNumber(v));
        return v;
    }

    void read(std::string_view key, float& out, const Range& range) {
        if (auto n = get(key)) out = static_cast<float>(number(n, key, range));
    }

    void read(std::string_view key, int& out, const Range& range) {
        auto n = get(key);
        if (!n) return;
        auto i = n->as_integer();
        if (!i) fail(n, key, "expected an integer, got " + typeName(n->type()));
        double v = static_cast<double>(i->get());
        if (!range.contains(v))
            fail(n, key, "must be in " + range.text() + ", got " + std::to_string(i->get()));
        out = static_cast<int>(i->get());
    }

    void read(std::string_view key, bool& out) {
        auto n = get(key);
        if (!n) return;
        auto b = n->as_boolean();
        if (!b) fail(n, key, "expected true or false, got " + typeName(n->type()));
        out = b->get();
    }

    void read(std::string_view key, std::string& out) {
        auto n = get(key);
        if (!n) return;
        auto s = n->as_string();
        if (!s) fail(n, key, "expected a string, got " + typeName(n->type()));
        out = s->get();
    }

    template <size_t N>
    void read(std::string_view key, std::array<float, N>& out, const Range& range) {
        auto n = get(key);
        if (!n) return;
        auto a = n->as_array();
        if (!a || a->size() != N)
            fail(n, key, "expected an array of " + std::to_string(N) + " numbers, got " +
                             (a ? "an array of " + std::to_string(a->size()) : typeName(n->type())));
        for (size_t i = 0; i < N; ++i) {
            const toml::node* e = a->get(i);
            // An element read from the file has its own position; one of a --set has not.
            const toml::node* where = ctx_.override_of.count(n) ? n : e;
            double v;
            if (auto iv = e->as_integer()) v = static_cast<double>(iv->get());
            else if (auto fv = e->as_floating_point()) v = fv->get();
            else fail(where, key, "element " + std::to_string(i) + ": expected a number, got " +
                                      typeName(e->type()));
            if (!std::isfinite(v))
                fail(where, key, "element " + std::to_string(i) + " must be a finite number, got " +
                                     formatNumber(v));
            if (!range.contains(v))
                fail(where, key, "element " + std::to_string(i) + " must be in " + range.text() +
                                     ", got " + formatNumber(v));
            out[i] = static_cast<float>(v);
        }
    }

    template <typename E, size_t N>
    void readEnum(std::string_view key, E& out, const std::pair<const char*, E> (&names)[N]) {
        auto n = get(key);
        if (!n) return;
        auto s = n->as_string();
        std::string choices;
        for (size_t i = 0; i < N; ++i) choices += std::string(i ? ", \"" : "\"") + names[i].first + "\"";
        if (!s) fail(n, key, "expected one of " + choices + ", got " + typeName(n->type()));
        for (auto& [name, value] : names) {
            if (s->get() == name) {
                out = value;
                return;
            }
        }
        fail(n, key, "expected one of " + choices + ", got \"" + s->get() + "\"");
    }

    // A sub-table, or null when absent; a non-table is an error.
    const toml::table* table(std::string_view key) {
        auto n = get(key);
        if (!n) return nullptr;
        auto t = n->as_table();
        if (!t) fail(n, key, "expected a table, got " + typeName(n->type()));
        return t;
    }

    // Every key the reader was not asked for is unknown.
    void finish() const {
        for (auto&& [k, v] : table_) {
            if (used_.count(std::string(k.str()))) continue;
            const toml::node* where = &v;
            if (!ctx_.override_of.count(&v) && k.source().begin.line != 0) {
                const auto& src = k.source();
                throw PresetError(ctx_.file, static_cast<int>(src.begin.line),
                                  static_cast<int>(src.begin.column), path(k.str()), "unknown key",
                                  false);
            }
            ctx_.fail(where, path(k.str()), "unknown key");
        }
    }

    const Context& context() const { return ctx_; }

private:
    const Context& ctx_;
    const toml::table& table_;
    std::string prefix_;
    std::set<std::string> used_;
};

const std::pair<const char*, Projection> kProjections[] = {
    {"perspective", Projection::Perspective}, {"orthographic", Projection::Orthographic}};
const std::pair<const char*, ShadingModel> kShadingModels[] = {
    {"flat", ShadingModel::Flat}, {"gouraud", ShadingModel::Gouraud}, {"phong", ShadingModel::Phong},
    {"custom", ShadingModel::Custom}};
const std::pair<const char*, DebugView> kDebugViews[] = {{"shaded", DebugView::Shaded},
                                                         {"normals", DebugView::Normals},
                                                         {"depth", DebugView::Depth},
                                                         {"uv", DebugView::Uv},
                                                         {"mip_levels", DebugView::MipLevels},
                                                         {"tangents", DebugView::Tangents}};
const std::pair<const char*, TextureFilter> kMagFilters[] = {{"nearest", TextureFilter::Nearest},
                                                             {"linear", TextureFilter::Linear}};
const std::pair<const char*, TextureFilter> kMinFilters[] = {
    {"nearest", TextureFilter::Nearest},
    {"linear", TextureFilter::Linear},
    {"nearest_mipmap_nearest", TextureFilter::NearestMipmapNearest},
    {"linear_mipmap_nearest", TextureFilter::LinearMipmapNearest},
    {"nearest_mipmap_linear", TextureFilter::NearestMipmapLinear},
    {"linear_mipmap_linear", TextureFilter::LinearMipmapLinear}};
const std::pair<const char*, WrapMode> kWrapModes[] = {{"repeat", WrapMode::Repeat},
                                                       {"mirrored_repeat", WrapMode::MirroredRepeat},
                                                       {"clamp_to_edge", WrapMode::ClampToEdge},
                                                       {"clamp_to_border", WrapMode::ClampToBorder}};
const std::pair<const char*, ParallaxMode> kParallaxModes[] = {{"off", ParallaxMode::Off},
                                                               {"offset", ParallaxMode::Offset},
                                                               {"steep", ParallaxMode::Steep},
                                                               {"occlusion", ParallaxMode::Occlusion}};

float length3(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

void readCamera(TableReader& r, CameraSettings& c) {
    r.readEnum("projection", c.projection, kProjections);
    r.read("position", c.position, kCoordinate);
    r.read("target", c.target, kCoordinate);
    r.read("up", c.up, kCoordinate);
    r.read("fov_y", c.fov_y, Range{0.0, 180.0, true, true});
    r.read("near", c.near, Range{0.0, kHuge, true, false});
    r.read("far", c.far, Range{0.0, kHuge, true, false});
    r.read("ortho_height", c.ortho_height, Range{0.0, kHuge, true, false});
    r.finish();
    if (c.far <= c.near)
        r.fail(r.get("far"), "far", "must be greater than near (" + formatNumber(c.near) + ")");
    Vec3 d{c.target[0] - c.position[0], c.target[1] - c.position[1], c.target[2] - c.position[2]};
    if (length3(d) < 1e-6f) r.fail(r.get("target"), "target", "must differ from camera.position");
    Vec3 cr{d[1] * c.up[2] - d[2] * c.up[1], d[2] * c.up[0] - d[0] * c.up[2],
            d[0] * c.up[1] - d[1] * c.up[0]};
    if (length3(cr) < 1e-6f * length3(d) * std::max(length3(c.up), 1e-30f) || length3(c.up) == 0.0f)
        r.fail(r.get("up"), "up", "must not be zero or parallel to the view direction");
}

void readMesh(TableReader& r, MeshSettings& m) {
    r.read("source", m.source);
    if (m.source.empty()) r.fail(r.get("source"), "source", "must name a built-in or a model file");
    r.read("resolution", m.resolution, Range{3, 1024});
    if (r.get("fit")) {
        r.read("fit", m.fit);
        m.fit_given = true;
    }
    r.finish();
}

void readTransform(TableReader& r, TransformSettings& t) {
    r.read("translate", t.translate, kCoordinate);
    r.read("rotate", t.rotate, Range{-36000.0, 36000.0});
    r.read("scale", t.scale, kCoordinate);
    for (int i = 0; i < 3; ++i)
        if (std::fabs(t.scale[i]) < 1e-6f)
            r.fail(r.get("scale"), "scale", "element " + std::to_string(i) +
                                                " must not be zero (the mesh would be flattened)");
    r.finish();
}

void readMaterial(TableReader& r, MaterialSettings& m) {
    r.read("color", m.color, kUnit);
    r.read("ambient", m.ambient, kUnit);
    r.read("diffuse", m.diffuse, kUnit);
    r.read("specular", m.specular, kUnit);
    r.read("shininess", m.shininess, Range{0.0, 10000.0, true, false});
    r.read("use_vertex_color", m.use_vertex_color);
    r.finish();
}

void readShading(TableReader& r, ShadingSettings& s) {
    r.readEnum("model", s.model, kShadingModels);
    r.read("toon_levels", s.toon_levels, Range{0, 256});
    if (s.toon_levels == 1)
        r.fail(r.get("toon_levels"), "toon_levels", "must be 0 (off) or at least 2, got 1");
    r.read("cull_backfaces", s.cull_backfaces);
    r.read("wireframe", s.wireframe);
    r.read("vertex", s.vertex);
    r.read("fragment", s.fragment);
    if (s.model == ShadingModel::Custom && (s.vertex.empty() || s.fragment.empty()))
        r.fail(r.get(s.vertex.empty() ? "vertex" : "fragment"), s.vertex.empty() ? "vertex" : "fragment",
               "shading.model = \"custom\" needs shading.vertex and shading.fragment (shader files, relative to the preset)");
    r.finish();
}

// [uniforms]: name = number, bool, or an array of 2 to 4 numbers.
void readUniforms(TableReader& r, const toml::table& t, std::map<std::string, UniformValue>& out) {
    for (auto&& [k, v] : t) {
        const std::string name(k.str());
        const toml::node* n = r.get(name);
        UniformValue u;
        if (auto b = n->as_boolean()) {
            u.values = {b->get() ? 1.0 : 0.0};
            u.is_bool = true;
        } else if (auto a = n->as_array()) {
            if (a->size() < 2 || a->size() > 4)
                r.fail(n, name, "expected a number, a boolean or an array of 2 to 4 numbers");
            for (size_t i = 0; i < a->size(); ++i) {
                const toml::node* e = a->get(i);
                if (!e->is_number()) r.fail(n, name, "element " + std::to_string(i) + ": expected a number");
                u.values.push_back(r.number(e, name, Range{-kHuge, kHuge}));
            }
        } else {
            u.values = {r.number(n, name, Range{-kHuge, kHuge})};
        }
        out[name] = u;
    }
    r.finish();
}

void readLight(TableReader& r, Light& l) {
    r.read("position", l.position, kCoordinate);
    r.read("color", l.color, Range{0.0, 16.0});
    r.read("attenuation_distance", l.attenuation_distance, Range{0.0, kHuge});
    r.read("enabled", l.enabled);
    r.finish();
}

void readFog(TableReader& r, FogSettings& f) {
    r.read("enabled", f.enabled);
    r.read("color", f.color, kUnit);
    r.read("distance", f.distance, Range{0.0, kHuge, true, false});
    r.finish();
}

void readTexture(TableReader& r, TextureSettings& t) {
    r.read("diffuse", t.diffuse);
    r.read("normal", t.normal);
    r.read("height", t.height);
    r.read("specular", t.specular);
    r.readEnum("mag_filter", t.mag_filter, kMagFilters);
    r.readEnum("min_filter", t.min_filter, kMinFilters);
    r.read("mipmaps", t.mipmaps);
    r.read("lod_bias", t.lod_bias, Range{-16.0, 16.0});
    r.read("min_lod", t.min_lod, Range{-1000.0, 1000.0});
    r.read("max_lod", t.max_lod, Range{-1000.0, 1000.0});
    if (t.max_lod < t.min_lod)
        r.fail(r.get("max_lod"), "max_lod", "must not be below min_lod (" + formatNumber(t.min_lod) + ")");
    // Drivers offer at most 16; the renderer clamps to this one's maximum and says so.
    r.read("anisotropy", t.anisotropy, Range{1.0, 16.0});
    r.readEnum("wrap_s", t.wrap_s, kWrapModes);
    r.readEnum("wrap_t", t.wrap_t, kWrapModes);
    // RGB or RGBA; RGB is opaque.
    if (auto n = r.get("border_color"); n && n->as_array() && n->as_array()->size() == 3) {
        Vec3 rgb{};
        r.read("border_color", rgb, kUnit);
        t.border_color = {rgb[0], rgb[1], rgb[2], 1.0f};
    } else {
        r.read("border_color", t.border_color, kUnit);
    }
    r.read("uv_scale", t.uv_scale, Range{-1e4, 1e4});
    r.read("uv_offset", t.uv_offset, Range{-1e4, 1e4});
    r.finish();
}

void readParallax(TableReader& r, ParallaxSettings& p) {
    r.readEnum("mode", p.mode, kParallaxModes);
    r.read("steps", p.steps, Range{1, 256});
    r.read("height_scale", p.height_scale, Range{0.0, 1.0});
    r.finish();
}

void readOutput(TableReader& r, OutputSettings& o) {
    r.read("width", o.width, Range{1, 16384});
    r.read("height", o.height, Range{1, 16384});
    r.read("msaa", o.msaa, Range{0, 16});
    if (o.msaa != 0 && o.msaa != 2 && o.msaa != 4 && o.msaa != 8 && o.msaa != 16)
        r.fail(r.get("msaa"), "msaa",
               "must be 0 (off), 2, 4, 8 or 16 samples, got " + std::to_string(o.msaa));
    r.finish();
}

Scene readScene(const Context& ctx, const toml::table& root) {
    Scene scene;
    TableReader r(ctx, root, "");
    r.read("title", scene.title);
    r.read("description", scene.description);

    auto section = [&](std::string_view key, auto&& fn) {
        if (auto t = r.table(key)) {
            TableReader sub(ctx, *t, std::string(key));
            fn(sub);
        }
    };
    section("camera", [&](TableReader& s) { readCamera(s, scene.camera); });
    section("mesh", [&](TableReader& s) { readMesh(s, scene.mesh); });
    section("transform", [&](TableReader& s) { readTransform(s, scene.transform); });
    section("material", [&](TableReader& s) { readMaterial(s, scene.material); });
    section("shading", [&](TableReader& s) { readShading(s, scene.shading); });
    section("fog", [&](TableReader& s) { readFog(s, scene.fog); });
    section("background", [&](TableReader& s) {
        s.read("color", scene.background.color, kUnit);
        s.finish();
    });
    section("output", [&](TableReader& s) { readOutput(s, scene.output); });
    section("debug", [&](TableReader& s) {
        s.readEnum("view", scene.debug.view, kDebugViews);
        s.finish();
    });
    section("texture", [&](TableReader& s) { readTexture(s, scene.texture); });
    section("normal_map", [&](TableReader& s) {
        s.read("enabled", scene.normal_map.enabled);
        s.read("strength", scene.normal_map.strength, Range{0.0, 10.0});
        s.finish();
    });
    section("parallax", [&](TableReader& s) { readParallax(s, scene.parallax); });
    section("skybox", [&](TableReader& s) {
        s.read("source", scene.skybox.source);
        s.finish();
    });
    section("environment", [&](TableReader& s) {
        s.read("reflect", scene.environment.reflect, kUnit);
        s.finish();
    });
    if (auto t = r.table("uniforms")) {
        TableReader sub(ctx, *t, "uniforms");
        readUniforms(sub, *t, scene.uniforms);
    }

    if (auto n = r.get("lights")) {
        auto arr = n->as_array();
        if (!arr) r.fail(n, "lights", "expected an array of tables ([[lights]]), got " + typeName(n->type()));
        if (arr->size() > static_cast<size_t>(kMaxLights))
            r.fail(n, "lights", "at most " + std::to_string(kMaxLights) + " lights, got " +
                                    std::to_string(arr->size()));
        scene.lights.clear();
        for (size_t i = 0; i < arr->size(); ++i) {
            const toml::node* e = arr->get(i);
            std::string key = "lights." + std::to_string(i);
            auto t = e->as_table();
            if (!t) ctx.fail(e, key, "expected a table, got " + typeName(e->type()));
            Light light;
            TableReader lr(ctx, *t, key);
            readLight(lr, light);
            scene.lights.push_back(light);
        }
    }
    r.finish();
    return scene;
}

// ---------------------------------------------------------------------------
// --set: a dotted path into the TOML tree, created where it is missing.

bool isIndex(std::string_view s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

void remember(Context& ctx, const toml::node* n, const std::string& key) {
    ctx.override_of[n] = key;
    if (auto t = n->as_table())
        for (auto&& [k, v] : *t) remember(ctx, &v, key);
    if (auto a = n->as_array())
        for (auto& v : *a) remember(ctx, &v, key);
}

void applyOverride(Context& ctx, toml::table& root, const Override& ov) {
    auto failSet = [&](const std::string& msg) -> void {
        throw PresetError("", 0, 0, ov.key, msg, true);
    };
    toml::table value_doc;
    try {
        value_doc = toml::parse("value = " + ov.value, "--set " + ov.key);
    } catch (const toml::parse_error& e) {
        failSet("not a TOML value: " + std::string(e.description()) + " (strings need quotes: " +
                ov.key + "='\"text\"')");
    }
    if (value_doc.size() != 1) failSet("expected one TOML value");
    const toml::node& value = *value_doc.get("value");

    std::vector<std::string> parts;
    {
        std::string part;
        std::istringstream ss(ov.key);
        while (std::getline(ss, part, '.')) parts.push_back(part);
    }
    if (parts.empty() || ov.key.back() == '.')
        failSet("expected a dotted key such as shading.model");
    for (auto& p : parts)
        if (p.empty()) failSet("empty part in the key path");

    toml::node* cur = &root;
    for (size_t i = 0; i < parts.size(); ++i) {
        const std::string& part = parts[i];
        bool last = i + 1 == parts.size();
        bool next_is_index = !last && isIndex(parts[i + 1]);
        toml::node* child = nullptr;
        if (auto t = cur->as_table()) {
            if (isIndex(part)) failSet("'" + part + "' indexes something that is not an array");
            if (last) {
                value.visit([&](auto&& v) { t->insert_or_assign(part, v); });
                remember(ctx, t->get(part), ov.key);
                return;
            }
            child = t->get(part);
            if (!child) {
                if (next_is_index) t->insert_or_assign(part, toml::array{});
                else t->insert_or_assign(part, toml::table{});
                child = t->get(part);
                remember(ctx, child, ov.key);
            }
        } else if (auto a = cur->as_array()) {
            if (!isIndex(part)) failSet("'" + part + "' must be an index into an array");
            size_t idx = std::strtoul(part.c_str(), nullptr, 10);
            if (idx > a->size())
                failSet("index " + part + " is past the end (there are " + std::to_string(a->size()) +
                        "; the next one is " + std::to_string(a->size()) + ")");
            if (last) {
                if (idx == a->size()) value.visit([&](auto&& v) { a->push_back(v); });
                else value.visit([&](auto&& v) { a->replace(a->cbegin() + static_cast<ptrdiff_t>(idx), v); });
                remember(ctx, a->get(idx), ov.key);
                return;
            }
            if (idx == a->size()) {
                a->push_back(toml::table{});
                remember(ctx, a->get(idx), ov.key);
            }
            child = a->get(idx);
        } else {
            failSet("'" + parts[i - 1] + "' is not a table");
        }
        cur = child;
    }
}

}  // namespace

Override parseOverride(const std::string& text) {
    auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw PresetError("", 0, 0, text, "expected KEY=VALUE, e.g. shading.model=\"gouraud\"", true);
    return Override{text.substr(0, eq), text.substr(eq + 1)};
}

std::string describeKeyProblem(const PresetLocations& where, const std::string& preset_path, const std::string& key,
                               const std::string& message) {
    auto it = where.find(key);
    if (it != where.end() && it->second.from_override) return "--set " + key + ": " + message;
    if (it != where.end() && it->second.line > 0)
        return preset_path + ":" + std::to_string(it->second.line) + ":" + std::to_string(it->second.column) + ": " +
               key + ": " + message;
    // The key's default (the preset does not say it), or a scene made in the window.
    return (preset_path.empty() ? std::string() : preset_path + ": ") + key + ": " + message;
}

Scene loadPresetFromString(const std::string& toml_text, const std::string& file,
                           const std::vector<Override>& overrides, PresetLocations* locations) {
    Context ctx;
    ctx.file = file;
    ctx.locations = locations;
    if (locations) locations->clear();
    toml::table root;
    try {
        root = toml::parse(toml_text, file);
    } catch (const toml::parse_error& e) {
        throw PresetError(file, static_cast<int>(e.source().begin.line),
                          static_cast<int>(e.source().begin.column), "",
                          std::string(e.description()), false);
    }
    for (const auto& ov : overrides) {
        // A string value given without quotes (`shading.model=gouraud`) is what a
        // user means often enough to accept: a bare word is taken as a string.
        Override o = ov;
        bool bare_word = !o.value.empty() && o.value.find_first_of("\"'[]{}.,= ") == std::string::npos &&
                         std::isalpha(static_cast<unsigned char>(o.value[0])) && o.value != "true" &&
                         o.value != "false" && o.value != "inf" && o.value != "nan";
        if (bare_word) o.value = "\"" + o.value + "\"";
        applyOverride(ctx, root, o);
    }
    return readScene(ctx, root);
}

Scene loadPresetFile(const std::string& path, const std::vector<Override>& overrides, PresetLocations* locations) {
    std::string text;
    try {
        text = readRegularFile(path, kMaxTextFileBytes);
    } catch (const FileRefused& e) {
        throw PresetError(path, 0, 0, "", e.reason, false);
    }
    return loadPresetFromString(text, path, overrides, locations);
}

// ---------------------------------------------------------------------------
// Saving: every key, so that a saved preset documents the whole state.

namespace {
// The shortest decimal that reads back as the same float: 0.8, not 0.800000011920929.
double num(float f) {
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, f);
    return std::strtod(std::string(buf, res.ptr).c_str(), nullptr);
}

template <size_t N>
toml::array toArray(const std::array<float, N>& v) {
    toml::array a;
    for (float x : v) a.push_back(num(x));
    return a;
}
}  // namespace

std::string savePresetToString(const Scene& s) {
    toml::table root;
    root.insert("title", s.title);
    root.insert("description", s.description);
    root.insert("camera", toml::table{{"projection", toString(s.camera.projection)},
                                      {"position", toArray(s.camera.position)},
                                      {"target", toArray(s.camera.target)},
                                      {"up", toArray(s.camera.up)},
                                      {"fov_y", num(s.camera.fov_y)},
                                      {"near", num(s.camera.near)},
                                      {"far", num(s.camera.far)},
                                      {"ortho_height", num(s.camera.ortho_height)}});
    toml::table mesh{{"source", s.mesh.source}, {"resolution", s.mesh.resolution}};
    if (s.mesh.fit_given) mesh.insert("fit", s.mesh.fit);
    root.insert("mesh", std::move(mesh));
    root.insert("transform", toml::table{{"translate", toArray(s.transform.translate)},
                                         {"rotate", toArray(s.transform.rotate)},
                                         {"scale", toArray(s.transform.scale)}});
    root.insert("material", toml::table{{"color", toArray(s.material.color)},
                                        {"ambient", num(s.material.ambient)},
                                        {"diffuse", num(s.material.diffuse)},
                                        {"specular", num(s.material.specular)},
                                        {"shininess", num(s.material.shininess)},
                                        {"use_vertex_color", s.material.use_vertex_color}});
    toml::table shading{{"model", toString(s.shading.model)},
                        {"toon_levels", s.shading.toon_levels},
                        {"cull_backfaces", s.shading.cull_backfaces},
                        {"wireframe", s.shading.wireframe}};
    if (!s.shading.vertex.empty()) shading.insert("vertex", s.shading.vertex);
    if (!s.shading.fragment.empty()) shading.insert("fragment", s.shading.fragment);
    root.insert("shading", std::move(shading));
    toml::array lights;
    for (const Light& l : s.lights)
        lights.push_back(toml::table{{"position", toArray(l.position)},
                                     {"color", toArray(l.color)},
                                     {"attenuation_distance", num(l.attenuation_distance)},
                                     {"enabled", l.enabled}});
    root.insert("lights", std::move(lights));
    root.insert("fog", toml::table{{"enabled", s.fog.enabled},
                                   {"color", toArray(s.fog.color)},
                                   {"distance", num(s.fog.distance)}});
    root.insert("background", toml::table{{"color", toArray(s.background.color)}});
    root.insert("output", toml::table{{"width", s.output.width},
                                      {"height", s.output.height},
                                      {"msaa", s.output.msaa}});
    root.insert("debug", toml::table{{"view", toString(s.debug.view)}});
    const TextureSettings& t = s.texture;
    root.insert("texture", toml::table{{"diffuse", t.diffuse},
                                       {"normal", t.normal},
                                       {"height", t.height},
                                       {"specular", t.specular},
                                       {"mag_filter", toString(t.mag_filter)},
                                       {"min_filter", toString(t.min_filter)},
                                       {"mipmaps", t.mipmaps},
                                       {"lod_bias", num(t.lod_bias)},
                                       {"min_lod", num(t.min_lod)},
                                       {"max_lod", num(t.max_lod)},
                                       {"anisotropy", num(t.anisotropy)},
                                       {"wrap_s", toString(t.wrap_s)},
                                       {"wrap_t", toString(t.wrap_t)},
                                       {"border_color", toArray(t.border_color)},
                                       {"uv_scale", toArray(t.uv_scale)},
                                       {"uv_offset", toArray(t.uv_offset)}});
    root.insert("normal_map", toml::table{{"enabled", s.normal_map.enabled},
                                          {"strength", num(s.normal_map.strength)}});
    root.insert("parallax", toml::table{{"mode", toString(s.parallax.mode)},
                                        {"steps", s.parallax.steps},
                                        {"height_scale", num(s.parallax.height_scale)}});
    root.insert("skybox", toml::table{{"source", s.skybox.source}});
    root.insert("environment", toml::table{{"reflect", num(s.environment.reflect)}});
    if (!s.uniforms.empty()) {
        toml::table uniforms;
        for (const auto& [name, u] : s.uniforms) {
            if (u.is_bool) {
                uniforms.insert(name, !u.values.empty() && u.values[0] != 0.0);
            } else if (u.values.size() == 1) {
                uniforms.insert(name, num(float(u.values[0])));
            } else {
                toml::array a;
                for (double x : u.values) a.push_back(num(float(x)));
                uniforms.insert(name, std::move(a));
            }
        }
        root.insert("uniforms", std::move(uniforms));
    }
    std::ostringstream out;
    // Floats were rounded to their shortest float form above; print them so.
    out << toml::toml_formatter(root, toml::toml_formatter::default_flags | toml::format_flags::relaxed_float_precision)
        << "\n";
    return out.str();
}

void savePresetFile(const Scene& scene, const std::string& path) {
    writeFileAtomically(path, savePresetToString(scene));
}

}  // namespace sp
