// The window's panels: Scene controls (left), Preset (right: info, problems, presets, compare, stats),
// the Inspector and Matrices. They edit the scene and the window state, and mark it dirty when they do.
#pragma once

#include <vector>

#include <imgui.h>

#include "window/window_state.h"

namespace sp {

void drawUi(WindowState& s, const std::vector<Override>& overrides);

// The View section (in the Preset panel): docked or floating panels, the UI scale.
void drawViewSection(WindowState& s);

// Where the overlays on the view draw (the split's divider and labels, the probe's and the vertex's
// markers): over every panel, except while a dialog is open (the F1 shortcut list, the close prompt,
// any popup), when they go beneath everything, so that nothing is drawn over the dialog.
ImDrawList* overlayDrawList(const WindowState& s);

}  // namespace sp
