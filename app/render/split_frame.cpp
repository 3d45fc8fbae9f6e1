#include "render/split_frame.h"

#include <algorithm>
#include <cmath>

#include <epoxy/gl.h>

namespace sp {

SplitLayout splitLayout(const CompareSettings& compare, const FrameInput& frame) {
    SplitLayout l;
    l.side_by_side = compare.mode == CompareMode::SideBySide;
    l.left = l.right = frame;
    if (l.side_by_side) {
        l.split_x = frame.width / 2;
        l.left.width = l.split_x;
        l.right.width = frame.width - l.split_x;
        l.right.origin_x = frame.origin_x + l.split_x;
    } else {
        // On a whole pixel, with at least one column each side.
        l.split_x = std::clamp(int(std::lround(compare.divider * float(frame.width))), 1, std::max(1, frame.width - 1));
    }
    l.right.selected_object = -1;
    return l;
}

void drawSplit(Renderer& renderer, const Scene& left, const Scene& right, const std::string& preset_dir,
               const SplitLayout& l) {
    glEnable(GL_SCISSOR_TEST);
    for (int side = 0; side < 2; ++side) {
        const FrameInput& f = side ? l.right : l.left;
        renderer.prepare(side ? right : left, preset_dir);
        if (l.side_by_side) glScissor(f.origin_x, f.origin_y, f.width, f.height);
        else if (side == 0) glScissor(f.origin_x, f.origin_y, l.split_x, f.height);
        else glScissor(f.origin_x + l.split_x, f.origin_y, f.width - l.split_x, f.height);
        renderer.draw(side ? right : left, f);
    }
    glDisable(GL_SCISSOR_TEST);
}

}  // namespace sp
