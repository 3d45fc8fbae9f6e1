// Presets: TOML files that fill a Scene, and the Scene written back as TOML.
//
// Every key has a default (scene.h), unknown keys and wrong types are errors,
// and values out of range (NaN and infinities included) are errors. An error
// names where it is: `FILE:LINE:COL: key.path: what is wrong`, or
// `--set KEY: what is wrong` for a command-line override.
#pragma once

#include <map>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace sp {

struct PresetError : std::runtime_error {
    std::string file;      // preset path, or empty for a --set override
    int line = 0;          // 1-based; 0 when unknown
    int column = 0;
    std::string key;       // dotted key path, e.g. "lights.0.position"
    std::string message;   // what is wrong
    bool from_override = false;

    PresetError(std::string file, int line, int column, std::string key, std::string message,
                bool from_override);
};

// One `--set KEY=VALUE` override: a dotted key path (array elements by
// index, `lights.0.color`) and a TOML value.
struct Override {
    std::string key;
    std::string value;
};

// Splits "KEY=VALUE"; throws PresetError (from_override) when there is no '='.
Override parseOverride(const std::string& text);
// `text` as a TOML string value, quoted and escaped (for an override's VALUE): "a \"b\"" for a "b".
std::string tomlStringValue(const std::string& text);
// A key as TOML writes it: bare when it can be (A-Z a-z 0-9 _ -), else quoted.
std::string tomlKeyText(const std::string& key);

// Where a key's value was written: for messages about the value found later
// (a mesh file that does not load is reported at its `mesh.source` line).
struct KeyLocation {
    int line = 0, column = 0;    // 1-based; 0 when not in the file
    bool from_override = false;  // given by --set
};
using PresetLocations = std::map<std::string, KeyLocation>;  // dotted key path -> where

// "FILE:LINE:COL: KEY: MESSAGE" for a key the file holds, "--set KEY: MESSAGE"
// for an override, "FILE: KEY: MESSAGE" for a key left at its default.
std::string describeKeyProblem(const PresetLocations& where, const std::string& preset_path, const std::string& key,
                               const std::string& message);

// Reads a preset from TOML text; `file` is the name used in messages.
// Overrides are applied on top, as if the file had said them. `locations`,
// when given, receives where every key read came from.
Scene loadPresetFromString(const std::string& toml_text, const std::string& file,
                           const std::vector<Override>& overrides = {}, PresetLocations* locations = nullptr);

// Reads a preset file: a regular file of at most 1 MiB (core/bounded_read.h);
// a file that cannot be read is a PresetError at line 0 saying why.
Scene loadPresetFile(const std::string& path, const std::vector<Override>& overrides = {},
                     PresetLocations* locations = nullptr);

// savesAsTopLevelObject and objectKeyPrefix (how a scene's object keys are named) are in scene/scene.h.

// The value of one dotted key path ("shading.model", "objects.1.material.color",
// "objects.floor.mesh.source", "lights.0.color") as a preset writes it ("\"phong\"",
// "[0.8, 0.5, 0.3]"); nullopt when the scene has no such key. `material.color` on a
// scene of several objects is the first object's.
std::optional<std::string> presetValueText(const Scene& scene, const std::string& key);
// The same as a label shows it: a string without its quotes; `fallback` when there is no such key.
std::string presetValueLabel(const Scene& scene, const std::string& key, const std::string& fallback);

// Writes every key of the scene as a preset that loads back to the same scene.
std::string savePresetToString(const Scene& scene);

// What the writer writes, as a walk: each table by its path (an array's element by its index) and then
// its keys with their values as TOML text. The writer prints it; scene/preset_merge compares two.
struct PathPart {
    std::string key;
    long index = -1;  // the element of an array of tables ([[lights]]); -1 for a table
    bool operator==(const PathPart&) const = default;
    auto operator<=>(const PathPart&) const = default;
};
using TablePath = std::vector<PathPart>;
class PresetVisitor {
public:
    virtual ~PresetVisitor() = default;
    virtual void table(TablePath path, bool array_element) = 0;  // {} is the top level
    virtual void value(const std::string& key, const std::string& text) = 0;
};
void walkPreset(const Scene& scene, PresetVisitor& visitor);

// Writes the preset atomically: a temporary file beside `path`, then rename.
void savePresetFile(const Scene& scene, const std::string& path);

}  // namespace sp
