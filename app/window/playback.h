// The window's playback of a preset's [animation] (scene/animation.h): a clock
// that runs with real time while playing and loops at the duration; Space
// pauses and plays, `,` and `.` step one frame back and forth (and pause), the
// timeline slider seeks. The time uniform of custom shaders follows the same
// clock, so Space also freezes a shader animated by `time` alone.
#pragma once

#include "scene/scene.h"

namespace sp {

struct Playback {
    bool playing = true;
    double t = 0.0;      // seconds into the animation
    double last = -1.0;  // the window clock at the last advance; < 0 before the first

    // The frame on screen: round(t fps).
    long long frame(const AnimationSettings& a) const;
    // From the window clock `now`: t moves on by the time since the last call while playing, and wraps
    // at the duration (when there is one).
    void advance(const AnimationSettings& a, double now);
    // One frame forward (+1) or back (-1), pausing: t = (frame + step) / fps, wrapped.
    void step(const AnimationSettings& a, int step);
    void seek(const AnimationSettings& a, double seconds);
};

// The timeline: a small window at the bottom of the view with play/pause, the frame and a slider, in
// ImGui's units: centred at `centre_x`, its bottom at `bottom`, at most `width` wide. Returns whether
// the user changed the time.
bool drawTimeline(Playback& p, const AnimationSettings& a, float centre_x, float bottom, float width, float scale);

}  // namespace sp
