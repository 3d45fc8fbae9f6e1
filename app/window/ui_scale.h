// Classroom mode's UI scale (--ui-scale S, the View section's setting, else the monitor's content scale).
// Above 1 the font atlas is built at that size from DejaVu Sans (sharp at 2x, with Greek letters,
// sub- and superscripts and math symbols), not ImGui's 13-pixel bitmap font scaled up, and every size
// of the style grows with it. It can change between frames: the atlas is built again.
#pragma once

#include <imgui.h>

namespace sp {

class UiScale {
public:
    // Before the first frame: remembers the style as it is, at scale 1.
    void init();
    // Between frames (never between NewFrame and Render). Returns whether the atlas was built again.
    bool apply(float scale);
    float scale() const { return scale_; }

private:
    ImGuiStyle base_;
    float scale_ = 0.0f;
    bool backend_ready_ = false;
public:
    // After the OpenGL backend is initialised: later atlases are uploaded at once.
    void backendReady() { backend_ready_ = true; }
};

}  // namespace sp
