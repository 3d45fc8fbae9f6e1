// The window's panels: Scene controls (left), Preset (right: info, problems, presets, compare, stats),
// the Inspector and Matrices. They edit the scene and the window state, and mark it dirty when they do.
#pragma once

#include <vector>

#include "window/window_state.h"

namespace sp {

void drawUi(WindowState& s, const std::vector<Override>& overrides);

// The View section (in the Preset panel): docked or floating panels, the UI scale.
void drawViewSection(WindowState& s);

}  // namespace sp
