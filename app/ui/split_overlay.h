// The split view's decorations (the window's and headless --split's): the
// divider between the halves and a label on each naming the difference
// ("shading.model = phong" | "shading.model = gouraud"). Drawn with Dear
// ImGui into a draw list, so both front ends draw the same thing.
#pragma once

#include <string>
#include <utility>
#include <vector>

struct ImDrawList;
struct ImFont;

namespace sp {

struct SplitDecorations {
    float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;  // the view, in the draw list's pixels (top-left origin)
    float divider = 0.5f;  // where the halves meet, as a share of the width; < 0: side by side, no divider
    std::string left_label, right_label;
};

// Draws `d` into `list` with `font` at `font_size` pixels (null: ImGui's current font and size).
void drawSplitDecorations(ImDrawList* list, const SplitDecorations& d, ImFont* font = nullptr, float font_size = 0.0f);

// "KEY = VALUE, KEY = VALUE": a label from key/value pairs.
std::string splitLabel(const std::vector<std::pair<std::string, std::string>>& keys);

}  // namespace sp
