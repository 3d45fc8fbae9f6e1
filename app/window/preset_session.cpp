#include "window/preset_session.h"

#include <algorithm>
#include <filesystem>

#include "scene/preset_merge.h"

namespace sp {

namespace fs = std::filesystem;

// The selected object, or null when the scene has none.
SceneObject* selectedObject(WindowState& s) {
    if (s.scene.objects.empty()) return nullptr;
    s.selected = std::clamp(s.selected, 0, int(s.scene.objects.size()) - 1);
    return &s.scene.objects[size_t(s.selected)];
}

std::string presetDir(const WindowState& s) {
    return s.preset_path.empty() ? std::string() : fs::path(s.preset_path).parent_path().string();
}

// Loads a preset into the state; on error the scene is left as it was.
bool loadInto(WindowState& s, const std::string& given, const std::vector<Override>& overrides) {
    // Absolute, so that it compares with the paths the file watcher reports.
    const std::string path = fs::absolute(given).lexically_normal().string();
    try {
        PresetLocations where;
        Scene scene = loadPresetFile(path, overrides, &where);
        s.preset_locations = std::move(where);
        s.scene = scene;
        s.loaded = scene;
        s.playback = Playback{};
        s.preset_path = path;
        s.presets.current = path;
        s.presets.message = "loaded " + path;
        s.presets.message_is_error = false;
        s.dirty = true;
        return true;
    } catch (const PresetError& e) {
        s.presets.message = e.what();
        s.presets.message_is_error = true;
        return false;
    }
}

// Writes the scene as a preset: temporary file + rename, so a failed save leaves the old file whole. Over
// an existing preset only what changed is rewritten and its comments stay; when its layout cannot hold
// the scene (an object added), it is saved beside, and the window goes on with that file.
void saveTo(WindowState& s, const std::string& asked) {
    try {
        const PresetSave saved = savePresetKeepingLayout(s.scene, asked);
        const std::string& path = saved.path;
        s.preset_path = s.presets.current = path;
        s.loaded = s.scene;
        s.presets.message = saved.note.empty() ? "saved " + path + (saved.layout_kept ? " (its comments kept)" : "")
                                               : saved.note;
        s.presets.message_is_error = false;
        if (std::find(s.presets.files.begin(), s.presets.files.end(), path) == s.presets.files.end())
            s.presets.files.push_back(path);
    } catch (const std::exception& e) {
        s.presets.message = e.what();
        s.presets.message_is_error = true;
    }
}

}  // namespace sp
