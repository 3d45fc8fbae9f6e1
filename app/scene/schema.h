// The preset schema: every key of the preset format declared once.
//
// A key's declaration (scene/schema.cpp) holds its name, type, default (the
// struct's in-class default in scene.h), valid range, enum names, unit and
// the one-line meaning with its formula. From it come: reading and its error
// messages, saving, `--set`, the window's widgets and their tooltips, the
// Markdown reference (`playground --print-preset-reference`, docs/presets.md)
// and, for enums, the GLSL `#define`s of the shader variants.
//
// Only the standard library here: no toml++, no ImGui. Each front end walks
// the tables with its own code (scene/preset.cpp, ui/schema_widgets.cpp).
#pragma once

#include <cstddef>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/scene.h"

namespace sp::schema {

enum class KeyType { Bool, Int, Float, String, Vec2, Vec3, Vec4, IVec3, Enum };

// A closed or open interval that a number (each element of a vector) must lie in.
struct NumberRange {
    double lo = -1e6, hi = 1e6;
    bool lo_open = false, hi_open = false;

    bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
    std::string text() const;  // "[0, 1]", "(0, 1e+06]"
};

// An enum's preset names; the value is the C++ enumerator (scene.h). The
// GLSL names are DEFINE_NAME: `#define DEBUG_VIEW_UV 3`, and the variant's
// own value `#define DEBUG_VIEW DEBUG_VIEW_UV`.
struct EnumSpec {
    std::string define;                             // "DEBUG_VIEW"; "" when no shader reads it
    std::vector<std::pair<std::string, int>> values;  // preset name -> enumerator

    const char* nameOf(int value) const;  // "" when not a value of this list
    std::optional<int> valueOf(std::string_view name) const;
    std::string choices() const;          // "\"a\", \"b\""
    std::string defineOf(int value) const;  // "DEBUG_VIEW_UV"
    // "#define DEBUG_VIEW_SHADED 0" ... for every name, then "#define DEBUG_VIEW DEBUG_VIEW_UV".
    std::vector<std::string> defines(int value) const;
};

struct KeySpec {
    std::string name;
    KeyType type = KeyType::Float;
    size_t offset = 0;           // of the member in its section struct
    NumberRange range;           // numbers, and each element of a vector
    const EnumSpec* enums = nullptr;
    std::string unit;            // "degrees", "world units"; "" when none
    std::string doc;             // the meaning, with the formula
    bool colour = false;         // a Vec3/Vec4 shown as a colour picker
    bool rgb_or_rgba = false;    // a Vec4 that may be given as RGB (alpha 1)
    bool omit_empty = false;     // the writer leaves an empty string out
    // A key with no fixed default (mesh.fit): the offset of the bool that
    // records whether the preset gave it; the writer writes it only then.
    std::optional<size_t> given_offset;
    std::string default_text;    // for such a key, what applies when not given
    bool object_override = false;  // may be set per object ([objects.shading])

    template <class T>
    T& at(void* section) const {
        return *reinterpret_cast<T*>(static_cast<char*>(section) + offset);
    }
    template <class T>
    const T& at(const void* section) const {
        return *reinterpret_cast<const T*>(static_cast<const char*>(section) + offset);
    }
    // Enums are read and written as their int value (every scene enum is `: int`).
    int enumValue(const void* section) const {
        int v;
        std::memcpy(&v, static_cast<const char*>(section) + offset, sizeof v);
        return v;
    }
    void setEnumValue(void* section, int v) const { std::memcpy(static_cast<char*>(section) + offset, &v, sizeof v); }
    bool given(const void* section) const {
        return !given_offset || *reinterpret_cast<const bool*>(static_cast<const char*>(section) + *given_offset);
    }
    void setGiven(void* section) const {
        if (given_offset) *reinterpret_cast<bool*>(static_cast<char*>(section) + *given_offset) = true;
    }

    std::string typeText() const;      // "float", "vec3", "\"a\" | \"b\""
    std::string valueText(const void* section) const;  // as a preset writes it: 0.5, [1, 2, 3], "phong"
    // Copies this key's value from one section struct to another of its type.
    void copy(const void* from, void* to) const;
};

// A rule across keys (far > near) or on a value beyond its range (toon
// levels 1): which key is wrong and why.
struct KeyProblem {
    std::string key;
    std::string message;
};

// One TOML table of the preset ([camera]) or the element of an array of
// tables ([[lights]]).
struct SectionSpec {
    std::string name;      // "camera"; "" for the top level
    std::string title;     // "[camera]", "[[lights]]", "Top level"
    std::string doc;       // Markdown shown above its key table
    std::string notes;     // Markdown shown below it
    std::vector<KeySpec> keys;
    std::function<std::optional<KeyProblem>(const void* section)> check;
    std::shared_ptr<const void> defaults;  // a default-constructed section struct
    // Sub-tables the section holds beside its keys, read by their own specs ([animation] light, objects).
    std::vector<std::string> nested;
    // A copy of a section struct, and assigning one back: an editor keeps the
    // value before an edit and restores it when the edit breaks a rule.
    std::function<std::shared_ptr<void>(const void*)> clone;
    std::function<void(void* to, const void* from)> assign;

    const KeySpec* find(std::string_view key) const;
    std::optional<KeyProblem> validate(const void* section) const {
        return check ? check(section) : std::nullopt;
    }
};

// Where a section of the scene-wide state is in a Scene.
struct SceneTable {
    const SectionSpec* spec;
    void* (*in)(Scene&);
    const void* in_const(const Scene& s) const { return in(const_cast<Scene&>(s)); }
};
// Where a section of an object is in a SceneObject.
struct ObjectTable {
    const SectionSpec* spec;
    void* (*in)(SceneObject&);
    // Its keys may come from a model file's materials ([material], [texture],
    // [normal_map]): the reader records those the preset sets (SceneObject::preset_keys).
    bool from_file_materials = false;
    const void* in_const(const SceneObject& o) const { return in(const_cast<SceneObject&>(o)); }
};

struct Schema {
    SectionSpec top;  // title, description
    SectionSpec camera, shading, light, fog, background, output, debug, skybox, environment, depth, compare;
    SectionSpec mesh, transform, material, texture, normal_map, parallax;
    SectionSpec object;     // [[objects]]: name, visible
    SectionSpec instances;  // [objects.instances]
    // [animation], its `light` track and each `objects.N` track.
    SectionSpec animation, animation_light, animation_object;
    EnumSpec camera_tracks;
    EnumSpec projections, shading_models, debug_views, mag_filters, min_filters, wrap_modes, parallax_modes,
        depth_funcs, mesh_normals, mesh_materials, compare_modes, toon_targets;
    std::vector<SceneTable> scene_tables;    // camera, shading, fog, ... depth: in file order
    std::vector<ObjectTable> object_tables;  // mesh, transform, material, texture, normal_map, parallax
};

const Schema& presetSchema();

// The whole preset reference as Markdown (docs/presets.md holds it).
std::string presetReferenceMarkdown();

// Shortest decimal that reads back as the same float: 0.8, not 0.800000011920929.
std::string formatFloat(double v);

}  // namespace sp::schema
