// The mouse over the 3D view: drags orbit (left) and pan (right, middle) the camera, the wheel zooms,
// a press on the split's divider drags it, and a click (press and release within 3 pixels, not over a
// panel) pins the armed inspector's probe or selects what is under it.
#pragma once

#include "platform/glfw_window.h"
#include "render/renderer.h"
#include "window/window_state.h"

namespace sp {

struct MouseFrame {
    double x = 0, y = 0;     // the cursor now, window coordinates
    float dx = 0, dy = 0;    // its motion since the last frame
    bool clicked = false;    // a click on the view ended this frame, at s.click
};

class MouseInput {
public:
    explicit MouseInput(GlfwWindow& window);
    // Camera, divider and click from this frame's button events; `over_ui`: ImGui wants the mouse.
    MouseFrame update(WindowState& s, const InputEvents& input, bool over_ui);

private:
    GlfwWindow& window_;
    double last_x_ = 0, last_y_ = 0;
};

// A click on the view: the armed inspector pins its probe there; otherwise the ID buffer picks the object
// or light under it. Returns whether anything the panels show changed.
bool handleViewClick(WindowState& s, Renderer& renderer, const FrameInput& frame);

}  // namespace sp
