#include "ui/schema_widgets.h"

#include "ui/formula_text.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

namespace sp::ui {

using schema::KeySpec;
using schema::KeyType;

namespace {

// The widget's limits: the schema's range, an open end moved just inside it.
float lowOf(const KeySpec& k) {
    double lo = k.range.lo;
    if (k.range.lo_open) lo = lo == 0.0 ? 1e-5 : lo + std::fabs(lo) * 1e-6;
    return float(lo);
}
float highOf(const KeySpec& k) {
    double hi = k.range.hi;
    if (k.range.hi_open) hi = hi - std::fabs(hi) * 1e-6;
    return float(hi);
}

// Markdown of the docs, as plain text for a tooltip.
std::string plain(const std::string& md) {
    std::string out;
    for (size_t i = 0; i < md.size(); ++i) {
        if (md[i] == '`') continue;
        if (md[i] == '\\' && i + 1 < md.size() && md[i + 1] == '|') continue;
        out += md[i];
    }
    return out;
}

bool floatWidget(const KeySpec& k, const char* label, float* v, int n) {
    const float lo = lowOf(k), hi = highOf(k);
    const ImGuiSliderFlags clamp = ImGuiSliderFlags_AlwaysClamp;
    // A bounded range of moderate width is a slider; coordinates and open-ended distances are drags.
    if (hi - lo <= 1000.0f && n == 1) {
        const bool log = lo > 0.0f && hi / lo >= 100.0f;
        return ImGui::SliderFloat(label, v, lo, hi, "%.3f", clamp | (log ? ImGuiSliderFlags_Logarithmic : 0));
    }
    const float speed = hi - lo <= 2.0f ? 0.005f : 0.02f;
    const ImGuiSliderFlags flags = clamp | (lo > 0.0f ? ImGuiSliderFlags_Logarithmic : 0);
    switch (n) {
        case 1: return ImGui::DragFloat(label, v, speed, lo, hi, "%.4g", flags);
        case 2: return ImGui::DragFloat2(label, v, speed, lo, hi, "%.3f", flags);
        case 3: return ImGui::DragFloat3(label, v, speed, lo, hi, "%.3f", flags);
        default: return ImGui::DragFloat4(label, v, speed, lo, hi, "%.3f", flags);
    }
}

bool drawValue(const KeySpec& k, const char* label, void* section) {
    switch (k.type) {
        case KeyType::Bool: return ImGui::Checkbox(label, &k.at<bool>(section));
        case KeyType::Int: {
            int& v = k.at<int>(section);
            const int lo = int(k.range.lo), hi = int(k.range.hi);
            if (hi - lo <= 1024) return ImGui::SliderInt(label, &v, lo, hi, "%d", ImGuiSliderFlags_AlwaysClamp);
            return ImGui::DragInt(label, &v, 1.0f, lo, hi, "%d", ImGuiSliderFlags_AlwaysClamp);
        }
        case KeyType::Float: return floatWidget(k, label, &k.at<float>(section), 1);
        case KeyType::String: return ImGui::InputText(label, &k.at<std::string>(section));
        case KeyType::Vec2: return floatWidget(k, label, k.at<Vec2>(section).data(), 2);
        case KeyType::Vec3: {
            Vec3& v = k.at<Vec3>(section);
            if (!k.colour) return floatWidget(k, label, v.data(), 3);
            // Colours above 1 (a light's C_l up to 16) are HDR: typed or dragged, clamped to the range.
            const bool hdr = k.range.hi > 1.0;
            bool c = ImGui::ColorEdit3(label, v.data(), hdr ? ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_Float : 0);
            for (float& x : v) x = std::clamp(x, float(k.range.lo), float(k.range.hi));
            return c;
        }
        case KeyType::Vec4: {
            Vec4& v = k.at<Vec4>(section);
            bool c = ImGui::ColorEdit4(label, v.data());
            for (float& x : v) x = std::clamp(x, float(k.range.lo), float(k.range.hi));
            return c;
        }
        case KeyType::IVec3:
            return ImGui::DragInt3(label, k.at<IVec3>(section).data(), 0.2f, int(k.range.lo), int(std::min(k.range.hi, 4096.0)),
                                   "%d", ImGuiSliderFlags_AlwaysClamp);
        case KeyType::Enum: {
            const int value = k.enumValue(section);
            bool c = false;
            if (ImGui::BeginCombo(label, k.enums->nameOf(value))) {
                for (const auto& [name, v] : k.enums->values)
                    if (ImGui::Selectable(name.c_str(), v == value)) {
                        k.setEnumValue(section, v);
                        c = v != value;
                    }
                ImGui::EndCombo();
            }
            return c;
        }
    }
    return false;
}

}  // namespace

std::string keyTooltip(const KeySpec& k) {
    std::string tip = plain(k.doc);
    if (!k.unit.empty()) tip += "\nunit: " + k.unit;
    if (k.type == KeyType::Int || k.type == KeyType::Float || k.type == KeyType::Vec2 || k.type == KeyType::Vec3 ||
        k.type == KeyType::Vec4 || k.type == KeyType::IVec3)
        tip += "\nrange: " + k.range.text();
    return tip;
}

bool keyWidget(const schema::SectionSpec& spec, std::string_view key, void* section, const char* label, const char* extra) {
    const KeySpec* k = spec.find(key);
    if (!k) return false;
    const std::string name = label ? std::string(label) : k->name;
    std::shared_ptr<void> before = spec.clone(section);
    bool changed = drawValue(*k, name.c_str(), section);
    if (ImGui::IsItemHovered()) {
        std::string tip = (spec.name.empty() ? "" : spec.name + ".") + k->name + ": " + keyTooltip(*k);
        if (extra) tip += std::string("\n") + extra;
        formulaTooltip(tip);
    }
    if (changed) {
        k->setGiven(section);
        if (auto problem = spec.validate(section)) {
            // The reader would refuse it: keep the value before the edit, and say why.
            spec.assign(section, before.get());
            ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.2f, 1.0f), "%s: %s", problem->key.c_str(), problem->message.c_str());
            return false;
        }
    }
    return changed;
}

bool sectionWidgets(const schema::SectionSpec& spec, void* section, std::initializer_list<std::string_view> skip) {
    bool c = false;
    for (const KeySpec& k : spec.keys) {
        if (std::find(skip.begin(), skip.end(), std::string_view(k.name)) != skip.end()) continue;
        c |= keyWidget(spec, k.name, section);
    }
    return c;
}

}  // namespace sp::ui
