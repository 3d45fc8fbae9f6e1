#include "ui/split_overlay.h"

#include <algorithm>

#include <imgui.h>

#include "ui/shown_text.h"

namespace sp {

namespace {

constexpr size_t kMaxLabelGlyphs = 160;

// A label on a dark rounded box, its top-left corner at `at`, kept inside [left, right].
void label(ImDrawList* list, ImFont* font, float size, ImVec2 at, float left, float right, const std::string& given,
           bool align_right) {
    // A caption, not a page: a long value (a title of thousands of characters) is cut to a few lines.
    const std::string text = shownText(given, kMaxLabelGlyphs);
    const ImVec2 extent = font->CalcTextSizeA(size, right - left - 12.0f, 0.0f, text.c_str());
    const float pad = 0.35f * size;
    float x = align_right ? at.x - extent.x - 2.0f * pad : at.x;
    x = std::max(left + 2.0f, std::min(x, right - extent.x - 2.0f * pad - 2.0f));
    const ImVec2 a(x, at.y), b(x + extent.x + 2.0f * pad, at.y + extent.y + 2.0f * pad);
    list->AddRectFilled(a, b, IM_COL32(0, 0, 0, 190), 0.3f * size);
    list->AddText(font, size, ImVec2(a.x + pad, a.y + pad), IM_COL32(255, 255, 255, 255), text.c_str(), nullptr,
                  right - left - 12.0f);
}

}  // namespace

void drawSplitDecorations(ImDrawList* list, const SplitDecorations& d, ImFont* font, float font_size) {
    if (!font) font = ImGui::GetFont();
    if (font_size <= 0.0f) font_size = ImGui::GetFontSize();
    const float margin = 0.5f * font_size;
    if (d.divider >= 0.0f) {
        const float x = d.x + d.divider * d.width;
        // Two pixels, light over a dark edge: visible on bright and dark scenes alike.
        list->AddRectFilled(ImVec2(x - 1.0f, d.y), ImVec2(x + 1.0f, d.y + d.height), IM_COL32(240, 240, 240, 255));
        label(list, font, font_size, ImVec2(x - margin, d.y + margin), d.x, x - 1.0f, d.left_label, true);
        label(list, font, font_size, ImVec2(x + margin, d.y + margin), x + 1.0f, d.x + d.width, d.right_label, false);
    } else {
        const float half = 0.5f * d.width;
        label(list, font, font_size, ImVec2(d.x + margin, d.y + margin), d.x, d.x + half, d.left_label, false);
        label(list, font, font_size, ImVec2(d.x + half + margin, d.y + margin), d.x + half, d.x + d.width,
              d.right_label, false);
    }
}

std::string splitLabel(const std::vector<std::pair<std::string, std::string>>& keys) {
    std::string out;
    for (const auto& [k, v] : keys) out += (out.empty() ? "" : ", ") + k + " = " + v;
    return out;
}

}  // namespace sp
