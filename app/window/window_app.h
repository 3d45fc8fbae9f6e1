// The window front end: a GLFW window, Dear ImGui panels over the scene
// state, an orbit camera, presets loaded and saved from the UI. It drives the
// same Renderer as the headless front end, into the same OffscreenTarget,
// so the 3D frame is the headless image of the same scene.
#pragma once

#include <string>
#include <vector>

#include "io/model_loader.h"
#include "io/resource_paths.h"
#include "scene/preset.h"

namespace sp {

struct WindowAppOptions {
    std::string preset;             // "" = presets/default.toml
    std::vector<Override> overrides;
    bool vsync = true;
    int frames = 0;                 // close after N frames; 0 = run until closed
    std::string screenshot;         // write the last 3D frame (no UI) here on closing
    bool hide_ui = false;
    bool log_reload_timing = false;  // one "reload-timing:" line per reload, for bench/reload_latency
    bool log_frame_times = false;    // on closing, the median interval between swaps (frames 10 on)
    ModelImportLimits model_limits;  // --model-memory-limit, --model-time-limit
    float ui_scale = 0.0f;           // --ui-scale; 0: the monitor's content scale
};

// Exit codes as headless mode: 0 ok, 2 bad input or no display, 1 environment.
int runWindow(const WindowAppOptions& options, const ResourceDirs& dirs);

}  // namespace sp
