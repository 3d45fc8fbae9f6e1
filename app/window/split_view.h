// The split view (C toggles it): the same scene twice, the right-hand side with compare.right applied,
// from the same camera, divided at compare.divider or side by side; and the Compare panel that edits it.
#pragma once

#include "render/renderer.h"
#include "window/window_state.h"

namespace sp {

// Makes the right-hand scene again when the scene changed: the scene as a preset, read back with
// compare.right on top (every key checked as --set checks it). Clears it when there is no split.
void updateCompare(WindowState& s);

// The split view's layout in framebuffer pixels: where the right side starts and each side's frame.
struct SplitLayout {
    bool side_by_side = false;
    int split_x = 0;             // the first column of the right side
    FrameInput left, right;
};
SplitLayout splitLayout(const Scene& scene, int fb_w, int fb_h, const FrameInput& base);

// The Compare panel: the keys the right-hand side changes, each removable, and one to add.
bool drawComparePanel(WindowState& s);

// The divider and the labels naming each side's values, in ImGui's foreground draw list.
void drawSplitOverlay(const WindowState& s, int fb_w, int fb_h);

// Draws both sides, each scissored to its part of the frame (the renderer is prepared for one scene at a
// time; meshes and textures the two share stay loaded). Leaves the renderer prepared for the right side.
void drawSplitFrame(Renderer& renderer, const WindowState& s, const FrameInput& frame);

// Takes the pinned probe again: on the right-hand side it inspects the right-hand scene.
// Returns whether the inspector's result changed.
bool updateSplitInspector(Renderer& renderer, WindowState& s, const FrameInput& frame);

}  // namespace sp
