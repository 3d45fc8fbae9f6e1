// Orbit, pan and zoom around the camera's target: edits CameraSettings only.
// Pure functions of the drag in pixels, so the window's mouse handling is
// testable without a window.
#pragma once

#include "scene/scene.h"

namespace sp {

// Rotates the position around the target: dx turns about `up`, dy tilts,
// 0.3 degrees per pixel; the elevation stays within 89 degrees of the horizon.
void orbitCamera(CameraSettings& camera, float dx_pixels, float dy_pixels);

// Moves position and target together so the point at the target's depth
// follows the cursor; `viewport_height` in the same pixels as the drag.
void panCamera(CameraSettings& camera, float dx_pixels, float dy_pixels, float viewport_height);

// Each scroll step moves 10% closer (or shrinks ortho_height by 10%).
void zoomCamera(CameraSettings& camera, float scroll_steps);

// When depth precision collapses: far / near so large that a 24-bit z-buffer
// cannot tell surfaces apart (z-fighting). Empty when fine.
std::string depthPrecisionWarning(const CameraSettings& camera);

}  // namespace sp
