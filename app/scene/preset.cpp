#include "scene/preset.h"

#include <algorithm>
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
#include "scene/schema.h"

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

using Range = schema::NumberRange;

constexpr double kHuge = 1e6;  // bound on uniform values, as on coordinates
constexpr size_t kMaxCompareKeys = 64;  // [compare] right: each is a reload of the preset to check
std::string stringText(const std::string& v);  // a TOML string, quoted and escaped (the writer's, below)

// A TOML value as the writer writes it (floats the shortest way that reads back the same), for the
// values of [compare] right; nested arrays and tables at most 8 deep.
std::string valueText(const toml::node& n, int depth = 0) {
    if (depth > 8) throw PresetError("", 0, 0, "compare.right", "values nested more than 8 deep", false);
    if (const auto* s = n.as_string()) return stringText(s->get());
    if (const auto* i = n.as_integer()) return std::to_string(i->get());
    if (const auto* f = n.as_floating_point()) return schema::formatFloat(f->get());
    if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
    if (const auto* a = n.as_array()) {
        std::string out = "[";
        for (size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + valueText(*a->get(i), depth + 1);
        return out + "]";
    }
    if (const auto* t = n.as_table()) {
        std::string out = "{";
        bool first = true;
        for (auto&& [k, v] : *t) {
            out += std::string(first ? " " : ", ") + stringText(std::string(k.str())) + " = " + valueText(v, depth + 1);
            first = false;
        }
        return out + " }";
    }
    return "\"\"";  // dates and times: no key of the schema takes one
}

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

    template <size_t N>
    void readInts(std::string_view key, std::array<int, N>& out, const Range& range) {
        auto n = get(key);
        if (!n) return;
        auto a = n->as_array();
        if (!a || a->size() != N)
            fail(n, key, "expected an array of " + std::to_string(N) + " integers, got " +
                             (a ? "an array of " + std::to_string(a->size()) : typeName(n->type())));
        for (size_t i = 0; i < N; ++i) {
            const toml::node* e = a->get(i);
            const toml::node* where = ctx_.override_of.count(n) ? n : e;
            auto iv = e->as_integer();
            if (!iv) fail(where, key, "element " + std::to_string(i) + ": expected an integer, got " + typeName(e->type()));
            if (!range.contains(double(iv->get())))
                fail(where, key, "element " + std::to_string(i) + " must be in " + range.text() + ", got " +
                                     std::to_string(iv->get()));
            out[i] = int(iv->get());
        }
    }

    // One of the enum's names; its value, or nothing when the key is absent.
    std::optional<int> readEnum(std::string_view key, const schema::EnumSpec& e) {
        auto n = get(key);
        if (!n) return std::nullopt;
        auto s = n->as_string();
        if (!s) fail(n, key, "expected one of " + e.choices() + ", got " + typeName(n->type()));
        if (auto v = e.valueOf(s->get())) return v;
        fail(n, key, "expected one of " + e.choices() + ", got \"" + s->get() + "\"");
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

using schema::KeySpec;
using schema::KeyType;
using schema::SectionSpec;

// Reads one key of a section, declared by `k`, into the section struct at `out`.
void readKey(TableReader& r, const KeySpec& k, void* out) {
    switch (k.type) {
        case KeyType::Bool: r.read(k.name, k.at<bool>(out)); break;
        case KeyType::Int: r.read(k.name, k.at<int>(out), k.range); break;
        case KeyType::Float: r.read(k.name, k.at<float>(out), k.range); break;
        case KeyType::String: r.read(k.name, k.at<std::string>(out)); break;
        case KeyType::Vec2: r.read(k.name, k.at<Vec2>(out), k.range); break;
        case KeyType::Vec3: r.read(k.name, k.at<Vec3>(out), k.range); break;
        case KeyType::Vec4:
            // RGB or RGBA where the schema allows it; RGB is opaque.
            if (auto n = r.get(k.name); k.rgb_or_rgba && n && n->as_array() && n->as_array()->size() == 3) {
                Vec3 rgb{};
                r.read(k.name, rgb, k.range);
                k.at<Vec4>(out) = {rgb[0], rgb[1], rgb[2], 1.0f};
            } else {
                r.read(k.name, k.at<Vec4>(out), k.range);
            }
            break;
        case KeyType::IVec3: r.readInts(k.name, k.at<IVec3>(out), k.range); break;
        case KeyType::Enum:
            if (auto v = r.readEnum(k.name, *k.enums)) k.setEnumValue(out, *v);
            break;
    }
}

// Reads the keys of `spec` that the table holds; returns the names read.
std::vector<std::string> readKeys(TableReader& r, const SectionSpec& spec, void* out, bool overridable_only = false) {
    std::vector<std::string> given;
    for (const KeySpec& k : spec.keys) {
        if (overridable_only && !k.object_override) continue;
        if (!r.get(k.name)) continue;
        readKey(r, k, out);
        k.setGiven(out);
        given.push_back(k.name);
    }
    return given;
}

// A whole table of one section: its keys, nothing else, and its cross-key rules.
std::vector<std::string> readSection(const Context& ctx, const toml::table& t, const std::string& prefix,
                                     const SectionSpec& spec, void* out) {
    TableReader r(ctx, t, prefix);
    std::vector<std::string> given = readKeys(r, spec, out);
    for (const std::string& n : spec.nested) r.get(n);  // read by their own specs (readNested)
    r.finish();
    if (auto p = spec.validate(out)) r.fail(r.get(p->key), p->key, p->message);
    return given;
}

// An object's table; the keys it sets of those a model's materials also give are recorded.
void readObjectTable(const Context& ctx, const toml::table& t, const std::string& prefix, const schema::ObjectTable& ot,
                     SceneObject& o) {
    std::vector<std::string> given = readSection(ctx, t, prefix, *ot.spec, ot.in(o));
    if (ot.from_file_materials)
        for (const std::string& k : given) o.markPresetKey(ot.spec->name + "." + k);
}

// [objects.shading] and [objects.depth]: some keys of a scene-wide section.
// The rules are checked on the object's effective settings (scene + override).
template <class Settings>
void readOverride(const Context& ctx, const toml::table& t, const std::string& prefix, const SectionSpec& spec,
                  const Settings& scene_value, ObjectOverride<Settings>& out) {
    TableReader r(ctx, t, prefix);
    out.keys = readKeys(r, spec, &out.values, true);
    std::sort(out.keys.begin(), out.keys.end());
    std::string allowed;
    for (const KeySpec& k : spec.keys)
        if (k.object_override) allowed += (allowed.empty() ? "" : ", ") + k.name;
    for (const KeySpec& k : spec.keys)
        if (!k.object_override && r.get(k.name))
            r.fail(r.get(k.name), k.name, "is scene-wide: set it in [" + spec.name + "] (per object: " + allowed + ")");
    r.finish();
    Settings effective = scene_value;
    for (const std::string& key : out.keys) spec.find(key)->copy(&out.values, &effective);
    if (auto p = spec.validate(&effective)) r.fail(r.get(p->key), p->key, p->message);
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
                u.values.push_back(double(float(r.number(e, name, Range{-kHuge, kHuge}))));
            }
        } else {
            // GL uniforms are floats: the value kept is the float the shader gets (and the writer writes).
            u.values = {double(float(r.number(n, name, Range{-kHuge, kHuge})))};
        }
        out[name] = u;
    }
    r.finish();
}

bool isIndex(std::string_view s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

// One [[objects]] element.
void readObject(const Context& ctx, const toml::table& t, const std::string& prefix, const Scene& scene,
                SceneObject& o) {
    const schema::Schema& S = schema::presetSchema();
    TableReader r(ctx, t, prefix);
    readKeys(r, S.object, &o);
    if (isIndex(o.name)) r.fail(r.get("name"), "name", "must not be a number (objects.N addresses by index)");
    if (o.name.find('.') != std::string::npos || o.name.find('=') != std::string::npos)
        r.fail(r.get("name"), "name", "must not contain '.' or '=' (it is part of --set objects.NAME.key paths)");
    for (const schema::ObjectTable& ot : S.object_tables)
        if (auto sub = r.table(ot.spec->name)) readObjectTable(ctx, *sub, r.path(ot.spec->name), ot, o);
    if (auto sub = r.table("instances")) readSection(ctx, *sub, r.path("instances"), S.instances, &o.instances);
    if (auto sub = r.table("shading")) readOverride(ctx, *sub, r.path("shading"), S.shading, scene.shading, o.shading);
    if (auto sub = r.table("depth")) readOverride(ctx, *sub, r.path("depth"), S.depth, scene.depth, o.depth);
    r.finish();
}

int lineOf(const toml::node* n) { return n ? int(n->source().begin.line) : 0; }

// [animation]'s tracks: `light = { ... }` and `objects.N.rotate_per_second`, checked against the
// scene's lights and objects once those are read.
void readAnimationTracks(const Context& ctx, const toml::table& root, Scene& scene) {
    const schema::Schema& S = schema::presetSchema();
    const toml::node* a = root.get("animation");
    if (!a || !a->as_table()) return;
    TableReader r(ctx, *a->as_table(), "animation");
    if (auto t = r.table("light")) {
        readSection(ctx, *t, "animation.light", S.animation_light, &scene.animation.light);
        const LightTrack& l = scene.animation.light;
        if (l.orbit && size_t(l.index) >= scene.lights.size()) {
            TableReader lr(ctx, *t, "animation.light");
            lr.fail(lr.get("index") ? lr.get("index") : nullptr, "index",
                    "names light " + std::to_string(l.index) + " but the scene has " +
                        std::to_string(scene.lights.size()) + " light(s)");
        }
    }
    if (auto t = r.table("objects")) {
        TableReader objects(ctx, *t, "animation.objects");
        for (auto&& [k, v] : *t) {
            const std::string key(k.str());
            const toml::node* n = objects.get(key);
            if (!isIndex(key) || key.size() > 4 || std::stoul(key) >= scene.objects.size())
                objects.fail(n, key, "must be the index of one of the scene's " + std::to_string(scene.objects.size()) +
                                        " object(s), counted from 0");
            const toml::table* track = n->as_table();
            if (!track) objects.fail(n, key, "expected a table such as { rotate_per_second = [0, 90, 0] }");
            readSection(ctx, *track, "animation.objects." + key, S.animation_object,
                        &scene.animation.objects[int(std::stoul(key))]);
        }
    }
}

Scene readScene(const Context& ctx, const toml::table& root) {
    const schema::Schema& S = schema::presetSchema();
    Scene scene;
    TableReader r(ctx, root, "");
    readKeys(r, S.top, &scene);
    for (const schema::SceneTable& st : S.scene_tables)
        if (auto t = r.table(st.spec->name)) readSection(ctx, *t, st.spec->name, *st.spec, st.in(scene));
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
            readSection(ctx, *t, key, S.light, &light);
            scene.lights.push_back(light);
        }
    }

    // The object tables at the top level: one object, as before [[objects]] existed.
    const toml::node* objects = r.get("objects");
    for (const schema::ObjectTable& ot : S.object_tables) {
        const toml::node* top = root.get(ot.spec->name);
        if (!top || !objects) continue;
        // Both in the file: name both lines. One of them from --set: say how to address an object's.
        if (!ctx.override_of.count(top) && !ctx.override_of.count(objects))
            r.fail(top, ot.spec->name,
                   "a top-level [" + ot.spec->name + "] cannot be mixed with [[objects]] (line " +
                       std::to_string(lineOf(objects->as_array() && !objects->as_array()->empty()
                                                 ? objects->as_array()->get(0)
                                                 : objects)) +
                       "): move its keys into an object's [objects." + ot.spec->name + "]");
        r.fail(top, ot.spec->name,
               "a top-level " + ot.spec->name + " cannot be mixed with [[objects]]: address an object's, e.g. objects.0." +
                   ot.spec->name);
    }
    if (objects) {
        auto arr = objects->as_array();
        if (!arr) r.fail(objects, "objects", "expected an array of tables ([[objects]]), got " + typeName(objects->type()));
        if (arr->size() > size_t(kMaxObjects))
            r.fail(objects, "objects",
                   "at most " + std::to_string(kMaxObjects) + " objects, got " + std::to_string(arr->size()));
        scene.objects.clear();
        std::map<std::string, size_t> names;
        for (size_t i = 0; i < arr->size(); ++i) {
            const toml::node* e = arr->get(i);
            std::string key = "objects." + std::to_string(i);
            auto t = e->as_table();
            if (!t) ctx.fail(e, key, "expected a table, got " + typeName(e->type()));
            SceneObject o;
            readObject(ctx, *t, key, scene, o);
            if (!o.name.empty()) {
                auto [it, fresh] = names.emplace(o.name, i);
                if (!fresh)
                    ctx.fail(t->get("name"), key + ".name",
                             "\"" + o.name + "\" is already the name of objects." + std::to_string(it->second));
            }
            scene.objects.push_back(std::move(o));
        }
    } else {
        SceneObject& o = scene.objects.front();
        for (const schema::ObjectTable& ot : S.object_tables)
            if (auto t = r.table(ot.spec->name)) readObjectTable(ctx, *t, ot.spec->name, ot, o);
    }
    readAnimationTracks(ctx, root, scene);
    r.finish();
    return scene;
}

// ---------------------------------------------------------------------------
// --set: a dotted path into the TOML tree, created where it is missing.

void remember(Context& ctx, const toml::node* n, const std::string& key) {
    ctx.override_of[n] = key;
    if (auto t = n->as_table())
        for (auto&& [k, v] : *t) remember(ctx, &v, key);
    if (auto a = n->as_array())
        for (auto& v : *a) remember(ctx, &v, key);
}

// `objects.NAME.x` becomes `objects.INDEX.x`; `mesh.x` on a preset with
// [[objects]] becomes `objects.0.mesh.x` when there is one object, and is an
// error that says how to address one when there are several.
void resolveObjectAddress(const toml::table& root, const std::string& key, std::vector<std::string>& parts) {
    auto failSet = [&](const std::string& msg) { throw PresetError("", 0, 0, key, msg, true); };
    const toml::node* node = root.get("objects");
    const toml::array* objects = node ? node->as_array() : nullptr;
    auto nameOf = [&](size_t i) -> std::string {
        const toml::table* t = objects->get(i) ? objects->get(i)->as_table() : nullptr;
        const toml::node* n = t ? t->get("name") : nullptr;
        return n && n->as_string() ? n->as_string()->get() : std::string();
    };
    if (parts[0] == "objects" && parts.size() > 1 && !isIndex(parts[1])) {
        std::string known;
        for (size_t i = 0; objects && i < objects->size(); ++i) {
            std::string n = nameOf(i);
            if (n == parts[1]) {
                parts[1] = std::to_string(i);
                return;
            }
            known += (known.empty() ? "" : ", ") + (n.empty() ? std::to_string(i) : "\"" + n + "\"");
        }
        failSet("no object is named \"" + parts[1] + "\"" +
                (known.empty() ? std::string(" (the preset has no [[objects]])") : " (the objects: " + known + ")"));
    }
    bool object_table = false;
    for (const schema::ObjectTable& ot : schema::presetSchema().object_tables) object_table |= ot.spec->name == parts[0];
    if (!object_table || !objects) return;
    if (objects->size() == 1) {
        parts.insert(parts.begin(), {"objects", "0"});
        return;
    }
    std::string rest = key;
    std::string example = objects->size() > 0 && !nameOf(0).empty() ? nameOf(0) : "NAME";
    failSet("the scene has " + std::to_string(objects->size()) + " objects: address one, e.g. objects.0." + rest +
            " or objects." + example + "." + rest);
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
    resolveObjectAddress(root, ov.key, parts);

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
    // A one-object preset written with [[objects]] says "objects.0.mesh.source" where messages say "mesh.source".
    if (it == where.end()) it = where.find("objects.0." + key);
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
    // [compare] right = { KEY = VALUE, ... }: taken out before the schema's reader sees the table (its
    // keys are key paths, not keys of [compare]), then checked as --set overrides of the same preset.
    struct CompareKey {
        std::string key, value;
        int line = 0, column = 0;
    };
    std::vector<CompareKey> right;
    if (toml::table* compare = root["compare"].as_table()) {
        if (toml::node* r = compare->get("right")) {
            const toml::table* t = r->as_table();
            const auto& src = r->source();
            if (!t)
                throw PresetError(file, int(src.begin.line), int(src.begin.column), "compare.right",
                                  "expected an inline table of key paths and values, such as right = { "
                                  "\"shading.model\" = \"gouraud\" }, got " + typeName(r->type()),
                                  ctx.override_of.count(r) > 0);
            if (t->size() > kMaxCompareKeys)
                throw PresetError(file, int(src.begin.line), int(src.begin.column), "compare.right",
                                  "at most " + std::to_string(kMaxCompareKeys) + " keys", false);
            for (auto&& [k, v] : *t)
                right.push_back({std::string(k.str()), valueText(v), int(v.source().begin.line), int(v.source().begin.column)});
            compare->erase("right");
        }
    }
    Scene scene = readScene(ctx, root);
    for (const CompareKey& c : right) {
        Context check;
        check.file = file;
        toml::table changed = root;
        try {
            applyOverride(check, changed, Override{c.key, c.value});
            readScene(check, changed);
        } catch (const PresetError& e) {
            throw PresetError(file, c.line, c.column, "compare.right.\"" + c.key + "\"", e.message, false);
        }
        scene.compare.right.emplace_back(c.key, c.value);
    }
    return scene;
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
// Saving: every key, so that a saved preset documents the whole state, in the
// schema's order. The text is written here rather than by toml++'s formatter,
// which prints a float with 17 digits (0.80000000000000004) or with 6
// (0.532821, which reads back as another float): a float is written as the
// shortest decimal that reads back as the same float.

namespace {

std::string floatText(float f) {
    std::string t = schema::formatFloat(f);
    if (t.find_first_of(".eE") == std::string::npos) t += ".0";  // TOML: a float needs a point or an exponent
    return t;
}

// A TOML string: toml++ quotes and escapes it.
std::string stringText(const std::string& v) {
    std::ostringstream o;
    o << toml::toml_formatter(toml::value<std::string>(v));
    return o.str();
}

// A key as TOML writes it: bare when it can be, else quoted.
std::string keyText(const std::string& k) {
    const bool bare = !k.empty() && k.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") ==
                                        std::string::npos;
    return bare ? k : stringText(k);
}

template <class T, size_t N>
std::string arrayText(const std::array<T, N>& v) {
    std::string s = "[";
    for (size_t i = 0; i < N; ++i) {
        if (i) s += ", ";
        if constexpr (std::is_same_v<T, int>) s += std::to_string(v[i]);
        else s += floatText(v[i]);
    }
    return s + "]";
}

std::string valueText(const schema::KeySpec& k, const void* section) {
    switch (k.type) {
        case schema::KeyType::Bool: return k.at<bool>(section) ? "true" : "false";
        case schema::KeyType::Int: return std::to_string(k.at<int>(section));
        case schema::KeyType::Float: return floatText(k.at<float>(section));
        case schema::KeyType::String: return stringText(k.at<std::string>(section));
        case schema::KeyType::Vec2: return arrayText(k.at<Vec2>(section));
        case schema::KeyType::Vec3: return arrayText(k.at<Vec3>(section));
        case schema::KeyType::Vec4: return arrayText(k.at<Vec4>(section));
        case schema::KeyType::IVec3: return arrayText(k.at<IVec3>(section));
        case schema::KeyType::Enum: return stringText(k.enums->nameOf(k.enumValue(section)));
    }
    return "";
}

// An object's table whose keys a model file's materials may give: a key is written when the preset sets it
// or it differs from the default, so that what the file gives stays the file's after a save.
struct PresetKeys {
    const SceneObject* object;
    std::string table;
    bool written(const schema::KeySpec& k, const schema::SectionSpec& spec, const void* section) const {
        return object->presetSets(table + "." + k.name) || valueText(k, section) != valueText(k, spec.defaults.get());
    }
};

// The keys of a section as `key = value` lines; `only` limits them to an override's.
// The keys of one section that the writer writes, in order: those given, a non-empty string of an
// omit_empty key, and for a model's materials only what the preset sets.
template <class Sink>
void sectionKeys(const schema::SectionSpec& spec, const void* section, const std::vector<std::string>* only,
                 const PresetKeys* preset_keys, Sink&& sink) {
    for (const schema::KeySpec& k : spec.keys) {
        if (only && std::find(only->begin(), only->end(), k.name) == only->end()) continue;
        if (preset_keys && !preset_keys->written(k, spec, section)) continue;
        if (!k.given(section)) continue;
        if (k.omit_empty && k.type == schema::KeyType::String && k.at<std::string>(section).empty()) continue;
        sink(k.name, valueText(k, section));
    }
}

std::string uniformText(const UniformValue& u) {
    if (u.is_bool) return !u.values.empty() && u.values[0] != 0.0 ? "true" : "false";
    if (u.values.size() == 1) return floatText(float(u.values[0]));
    std::string t = "[";
    for (size_t i = 0; i < u.values.size(); ++i) t += (i ? ", " : "") + floatText(float(u.values[i]));
    return t + "]";
}

}  // namespace

// Walks what a preset of `s` holds, as the writer lays it out: each table (with its path) and each key
// and value. The writer prints the walk; preset_merge compares two walks.
void walkPreset(const Scene& s, PresetVisitor& v) {
    const schema::Schema& S = schema::presetSchema();
    auto keys = [&](const schema::SectionSpec& spec, const void* section, const std::vector<std::string>* only = nullptr,
                    const PresetKeys* pk = nullptr) {
        sectionKeys(spec, section, only, pk, [&](const std::string& k, const std::string& t) { v.value(k, t); });
    };
    auto objectTable = [&](TablePath path, const schema::ObjectTable& ot, const SceneObject& o) {
        v.table(std::move(path), false);
        const PresetKeys pk{&o, ot.spec->name};
        keys(*ot.spec, ot.in_const(o), nullptr, ot.from_file_materials ? &pk : nullptr);
    };
    v.table({}, false);
    keys(S.top, &s);
    // Top-level keys come before the first table header.
    if (s.lights.empty()) v.value("lights", "[]");
    if (s.objects.empty()) v.value("objects", "[]");
    for (const schema::SceneTable& st : S.scene_tables) {
        v.table({{st.spec->name}}, false);
        keys(*st.spec, st.in_const(s));
    }
    // [compare] is the last scene table: its `right` follows its keys.
    if (!s.compare.right.empty()) {
        std::string t = "{";
        for (size_t i = 0; i < s.compare.right.size(); ++i)
            t += (i ? ", " : " ") + stringText(s.compare.right[i].first) + " = " + s.compare.right[i].second;
        v.value("right", t + " }");
    }
    // [animation]'s tracks, after its keys: sub-tables may follow other tables in TOML.
    if (s.animation.light != LightTrack{}) {
        v.table({{"animation"}, {"light"}}, false);
        keys(S.animation_light, &s.animation.light);
    }
    for (const auto& [index, track] : s.animation.objects) {
        v.table({{"animation"}, {"objects"}, {std::to_string(index)}}, false);
        keys(S.animation_object, &track);
    }
    for (size_t l = 0; l < s.lights.size(); ++l) {
        v.table({{"lights", long(l)}}, true);
        keys(S.light, &s.lights[l]);
    }
    if (savesAsTopLevelObject(s)) {
        // One object: the form without [[objects]], its tables at the top level.
        for (const schema::ObjectTable& ot : S.object_tables) objectTable({{ot.spec->name}}, ot, s.objects.front());
    } else {
        for (size_t i = 0; i < s.objects.size(); ++i) {
            const SceneObject& o = s.objects[i];
            const PathPart element{"objects", long(i)};
            v.table({element}, true);
            if (!o.name.empty()) v.value("name", stringText(o.name));
            v.value("visible", o.visible ? "true" : "false");
            for (const schema::ObjectTable& ot : S.object_tables) objectTable({element, {ot.spec->name}}, ot, o);
            if (o.instances != InstanceSettings{}) {
                v.table({element, {"instances"}}, false);
                keys(S.instances, &o.instances);
            }
            if (!o.shading.keys.empty()) {
                v.table({element, {"shading"}}, false);
                keys(S.shading, &o.shading.values, &o.shading.keys);
            }
            if (!o.depth.keys.empty()) {
                v.table({element, {"depth"}}, false);
                keys(S.depth, &o.depth.values, &o.depth.keys);
            }
        }
    }
    if (!s.uniforms.empty()) {
        v.table({{"uniforms"}}, false);
        for (const auto& [name, u] : s.uniforms) v.value(name, uniformText(u));
    }
}

namespace {

// The writer: the walk printed as TOML, a header per table ([[lights]] for an array's element, a
// sub-table of the last element as [objects.material]).
class PresetPrinter : public PresetVisitor {
public:
    void table(TablePath path, bool array_element) override {
        if (path.empty()) return;
        std::string header;
        for (const PathPart& p : path) header += (header.empty() ? "" : ".") + keyText(p.key);
        out << (array_element ? "\n[[" : "\n[") << header << (array_element ? "]]\n" : "]\n");
    }
    void value(const std::string& key, const std::string& text) override { out << keyText(key) << " = " << text << "\n"; }
    std::ostringstream out;
};

}  // namespace

std::optional<std::string> presetValueText(const Scene& scene, const std::string& key) {
    const schema::Schema& S = schema::presetSchema();
    std::vector<std::string> parts;
    for (size_t start = 0;;) {
        const size_t dot = key.find('.', start);
        parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    auto inSection = [](const schema::SectionSpec& spec, const void* section, const std::string& name) {
        const schema::KeySpec* k = spec.find(name);
        return k ? std::optional<std::string>(k->valueText(section)) : std::nullopt;
    };
    auto inObject = [&](const SceneObject& o, size_t at) -> std::optional<std::string> {
        if (parts.size() == at + 1) return inSection(S.object, &o, parts[at]);
        if (parts.size() != at + 2) return std::nullopt;
        if (parts[at] == S.instances.name) return inSection(S.instances, &o.instances, parts[at + 1]);
        for (const schema::ObjectTable& t : S.object_tables)
            if (t.spec->name == parts[at]) return inSection(*t.spec, t.in_const(o), parts[at + 1]);
        return std::nullopt;
    };
    if (parts.size() == 1) return inSection(S.top, &scene, parts[0]);
    if ((parts[0] == "objects" || parts[0] == "lights") && parts.size() >= 3) {
        size_t index = scene.objects.size();
        if (isIndex(parts[1])) index = size_t(std::stoul(parts[1].substr(0, 9)));
        if (parts[0] == "lights")
            return parts.size() == 3 && index < scene.lights.size() ? inSection(S.light, &scene.lights[index], parts[2])
                                                                    : std::nullopt;
        if (index >= scene.objects.size())
            for (size_t i = 0; i < scene.objects.size(); ++i)
                if (scene.objects[i].name == parts[1]) index = i;
        return index < scene.objects.size() ? inObject(scene.objects[index], 2) : std::nullopt;
    }
    if (parts.size() == 2)
        for (const schema::SceneTable& t : S.scene_tables)
            if (t.spec->name == parts[0]) return inSection(*t.spec, t.in_const(scene), parts[1]);
    return scene.objects.empty() ? std::nullopt : inObject(scene.objects.front(), 0);
}

std::string presetValueLabel(const Scene& scene, const std::string& key, const std::string& fallback) {
    std::string v = presetValueText(scene, key).value_or(fallback);
    if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front()) v = v.substr(1, v.size() - 2);
    return v;
}

std::string savePresetToString(const Scene& s) {
    PresetPrinter printer;
    walkPreset(s, printer);
    return printer.out.str();
}

void savePresetFile(const Scene& scene, const std::string& path) {
    writeFileAtomically(path, savePresetToString(scene));
}

std::string tomlStringValue(const std::string& text) { return stringText(text); }
std::string tomlKeyText(const std::string& key) { return keyText(key); }

}  // namespace sp
