// The split view (C toggles it): the same scene twice, the right-hand side with compare.right applied,
// from the same camera, divided at compare.divider or side by side; and the Compare panel that edits it.
#pragma once

#include "render/renderer.h"
#include "render/split_frame.h"
#include "window/window_state.h"

namespace sp {

// Makes the right-hand scene again when the scene changed: the scene as a preset, read back with
// compare.right on top (every key checked as --set checks it). Clears it when there is no split.
void updateCompare(WindowState& s);

// The scenes the view shows this frame (WindowState::shown, shown_right): at the playback's time `t`,
// each camera framed for its part of `frame` as the preset's [output] frames it headless (a side-by-side
// half for half of it), so that what the headless render shows stays in view when the view is narrower.
void updateShownScenes(WindowState& s, double t, const FrameInput& frame);

// The Compare panel: the keys the right-hand side changes, each removable, and one to add.
bool drawComparePanel(WindowState& s);

// The divider and the labels naming each side's values, in the overlays' draw list (overlayDrawList).
void drawSplitOverlay(const WindowState& s, int fb_w, int fb_h);

// Takes the pinned probe again: on the right-hand side it inspects the right-hand scene.
// Returns whether the inspector's result changed.
bool updateSplitInspector(Renderer& renderer, WindowState& s, const FrameInput& frame);

}  // namespace sp
