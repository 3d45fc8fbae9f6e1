// Small helpers shared by the panels: widgets on Vec3 and tooltips with formulas.
#pragma once

#include <imgui.h>

#include "scene/scene.h"
#include "ui/formula_text.h"

namespace sp::ui {

// Shows `text` when the last item is hovered: each parameter says where it enters the formula.
// The formula is drawn with Greek letters, subscripts and superscripts (ui/formula_text.h).
inline void tip(const char* text) {
    formulaTooltip(text);
}

inline bool colour(const char* label, Vec3& c, const char* tooltip) {
    bool changed = ImGui::ColorEdit3(label, c.data());
    tip(tooltip);
    return changed;
}

inline bool drag3(const char* label, Vec3& v, float speed, const char* tooltip, float lo = -1e6f, float hi = 1e6f) {
    bool changed = ImGui::DragFloat3(label, v.data(), speed, lo, hi, "%.3f");
    tip(tooltip);
    return changed;
}

inline bool slider(const char* label, float& v, float lo, float hi, const char* tooltip, const char* fmt = "%.3f",
                   ImGuiSliderFlags flags = 0) {
    bool changed = ImGui::SliderFloat(label, &v, lo, hi, fmt, flags | ImGuiSliderFlags_AlwaysClamp);
    tip(tooltip);
    return changed;
}

}  // namespace sp::ui
