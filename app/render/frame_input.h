// What one frame of the renderer is drawn for: the target's size and origin, the time, the selection.
// Inputs, never read inside the renderer (no clock, no window): the window and the headless runner fill
// them, so the same scene and FrameInput give the same pixels in both.
#pragma once

#include <cstdint>

namespace sp {

struct FrameInput {
    int width = 1;
    int height = 1;
    double time_seconds = 0.0;
    uint64_t frame_index = 0;
    int selected_object = -1;  // outlined (the window's selection); -1 none
    // Where the frame's viewport starts in the bound framebuffer (a split view's right image).
    int origin_x = 0, origin_y = 0;
};

}  // namespace sp
