// Saving a preset over a file keeps the file's comments and layout: only the values that changed are
// rewritten, each where toml++ says its text is; a new key is added at the end of its table (a new
// table at the end of the file); a key the scene no longer writes is removed with its line. The
// result is checked by reading it back: it must load to the scene being saved.
//
// A change the layout cannot hold (a light or an object added or removed, one object becoming
// several, a table written inline gaining a key) gives nullopt and says why in `why`: the caller
// saves beside the file instead (savePresetFile), so nothing the user wrote is lost either way.
#pragma once

#include <optional>
#include <string>

#include "scene/scene.h"

namespace sp {

struct MergedPreset {
    std::string text;
    int rewritten = 0, added = 0, removed = 0;  // values
};

// `source_text`: the file as it is now (`source_name` for messages). Throws nothing.
std::optional<MergedPreset> mergePresetText(const std::string& source_text, const std::string& source_name,
                                            const Scene& scene, std::string& why);

// What a save did.
struct PresetSave {
    std::string path;          // the file written: the one asked for, or beside it
    bool layout_kept = false;  // an existing preset was updated in place, its comments kept
    std::string note;          // why it was saved beside the file instead ("" when it was not)
};
// --save-preset and the window's Ctrl+S: over an existing preset, mergePresetText's text (atomically);
// when the layout cannot hold the scene, beside it as NAME.saved.toml (the first of NAME.saved-2.toml
// ... not taken), saying why; a new file (or one that is no preset) as savePresetFile writes it.
// Throws what writeFileAtomically throws.
PresetSave savePresetKeepingLayout(const Scene& scene, const std::string& path);

}  // namespace sp
