// Loading and saving presets from the window: the scene, what the file said, where it said each key.
#pragma once

#include <string>
#include <vector>

#include "window/window_state.h"

namespace sp {

// Loads a preset into the state; on error the scene is left as it was and the Presets panel says why.
bool loadInto(WindowState& s, const std::string& path, const std::vector<Override>& overrides);

// Writes the scene as a preset: temporary file + rename, so a failed save leaves the old file whole.
void saveTo(WindowState& s, const std::string& path);

}  // namespace sp
