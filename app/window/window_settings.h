// What the window remembers between runs, beside Dear ImGui's imgui.ini in the user's config folder
// ($XDG_CONFIG_HOME/shader-playground, else ~/.config/shader-playground): its size and position, the UI
// scale, whether the panels are docked, and the last preset (opened when no --preset is given).
// window.toml is written on closing, atomically; a missing, oversized or malformed file is the defaults
// (with a message naming the file and what was wrong), never a reason not to start.
#pragma once

#include <optional>
#include <string>

namespace sp {

struct RememberedWindow {
    std::optional<int> x, y;      // on the screen, screen units
    int width = 1280, height = 720;
    float ui_scale = 0.0f;        // 0: the monitor's content scale
    std::string last_preset;      // absolute; "" none
    std::optional<bool> docked;   // the panels in columns beside the view (D toggles); unset: docked in classroom mode
};

// The config folder (made if missing); "" when there is no HOME either.
std::string configFolder();

// Reads `path`; on any problem returns the defaults and sets `error` to "PATH:LINE: what".
RememberedWindow readRememberedWindow(const std::string& path, std::string* error = nullptr);
// Writes it (temporary file + rename). Throws std::runtime_error naming the path.
void writeRememberedWindow(const std::string& path, const RememberedWindow& w);

}  // namespace sp
