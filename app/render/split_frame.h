// The split view's drawing, shared by the window and headless --split / [compare]: the same camera twice,
// the left side the scene, the right side the scene with compare.right applied; divided at
// compare.divider (two scissored parts of one view) or side by side (two images, each half the frame).
#pragma once

#include <string>

#include "render/renderer.h"
#include "scene/scene.h"

namespace sp {

// Where the right side starts and each side's frame, in the framebuffer's pixels.
struct SplitLayout {
    bool side_by_side = false;
    int split_x = 0;  // the first column of the right side, from the frame's origin
    FrameInput left, right;
};
// `frame`: the whole area both sides share (side by side: each side gets half of its width).
SplitLayout splitLayout(const CompareSettings& compare, const FrameInput& frame);

// Draws both sides, each after its own scene's prepare() (meshes and textures the two share stay loaded)
// and scissored to its part; the selection outline only on the left. Leaves the renderer prepared for
// the right-hand scene.
void drawSplit(Renderer& renderer, const Scene& left, const Scene& right, const std::string& preset_dir,
               const SplitLayout& layout);

}  // namespace sp
