// The scene at a time t of its [animation] (scene.h's AnimationSettings):
// what the headless frames, the video and the window's playback all draw.
//   turntable: the camera's offset from its target turns about camera.up by
//              360 turns t / duration degrees (Rodrigues' rotation formula);
//   light orbit: the light's offset from the camera's target turns the same way;
//   objects.N.rotate_per_second: rotate(t) = rotate + rotate_per_second t.
#pragma once

#include "scene/scene.h"

namespace sp {

// Frame k's time: k / fps.
double animationTime(const AnimationSettings& a, long long frame);
// round(duration x fps): the frames of one run through; 0 without an animation.
int animationFrameCount(const AnimationSettings& a);
// The time the custom shaders' `time` uniform gets at t: t, or 0 when [animation] time = false.
double shaderTime(const AnimationSettings& a, double t);
// `scene` with its tracks applied at time t (seconds); the scene itself when duration is 0.
Scene animatedScene(const Scene& scene, double t);

}  // namespace sp
