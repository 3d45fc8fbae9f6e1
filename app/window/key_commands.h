// The window's keyboard shortcuts (F1 lists them: ui/panels.h drawShortcutsWindow).
#pragma once

#include <vector>

#include "platform/glfw_window.h"
#include "window/window_state.h"

namespace sp {

// Applies the keys pressed this frame, unless a text field has the keyboard.
void handleKeys(WindowState& s, const std::vector<KeyPress>& keys, bool imgui_wants_keyboard, bool& screenshot_requested);

}  // namespace sp
