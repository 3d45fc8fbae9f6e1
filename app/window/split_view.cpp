#include "window/split_view.h"
#include "window/window_panels.h"

#include <algorithm>

#include "geometry/transforms.h"
#include "scene/animation.h"

#include <algorithm>
#include <cmath>

#include <epoxy/gl.h>
#include <imgui.h>

#include "ui/split_overlay.h"
#include "ui/shown_text.h"

namespace sp {

void updateCompare(WindowState& s) {
    if (!s.compare_on || s.scene.compare.right.empty()) {
        s.right.reset();
        s.right_of.reset();
        s.compare_error.clear();
        return;
    }
    if (s.right_of && *s.right_of == s.scene) return;
    s.right_of = s.scene;
    std::vector<Override> keys;
    for (const auto& [k, v] : s.scene.compare.right) keys.push_back(Override{k, v});
    try {
        s.right = loadPresetFromString(savePresetToString(s.scene), s.preset_path.empty() ? "compare" : s.preset_path, keys);
        s.right->compare = s.scene.compare;
        s.compare_error.clear();
    } catch (const PresetError& e) {
        s.right.reset();
        s.compare_error = std::string("compare: ") + (std::string(e.what()).rfind("--set ", 0) == 0
                                                           ? std::string(e.what()).substr(6) : e.what());
    }
}


bool drawComparePanel(WindowState& s) {
    bool changed = false;
    CompareSettings& c = s.scene.compare;
    ImGui::TextWrapped("The right-hand side of the view changes these keys (C shows or hides the split).");
    for (size_t i = 0; i < c.right.size(); ++i) {
        ImGui::PushID(int(i));
        if (ImGui::SmallButton("x")) {
            c.right.erase(c.right.begin() + std::ptrdiff_t(i));
            changed = true;
            ImGui::PopID();
            break;
        }
        ImGui::SameLine();
        ImGui::Text("%s = %s", c.right[i].first.c_str(), c.right[i].second.c_str());
        ImGui::PopID();
    }
    static char key[128] = "shading.model", value[128] = "\"gouraud\"";
    ImGui::SetNextItemWidth(140);
    ImGui::InputText("##key", key, sizeof key);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(100);
    ImGui::InputText("##value", value, sizeof value);
    ImGui::SameLine();
    if (ImGui::Button("Add") && key[0] && value[0]) {
        c.right.emplace_back(key, value);
        s.compare_on = true;
        changed = true;
    }
    int mode = int(c.mode);
    if (ImGui::RadioButton("split", &mode, 0)) changed = true;
    ImGui::SameLine();
    if (ImGui::RadioButton("side by side", &mode, 1)) changed = true;
    c.mode = CompareMode(mode);
    if (!s.compare_error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", shownText(s.compare_error).c_str());
        ImGui::PopStyleColor();
    }
    return changed;
}

void drawSplitOverlay(const WindowState& s, int fb_w, int fb_h) {
    if (!s.right || fb_w <= 0) return;
    // Over the view, in screenshots of the window too, as --split draws them.
    const SplitLayout l = splitLayout(s.scene.compare, FrameInput{s.view_w, fb_h});
    std::vector<std::pair<std::string, std::string>> left_keys, right_keys;
    for (const auto& [k, v] : s.scene.compare.right) {
        left_keys.emplace_back(k, presetValueLabel(s.scene, k, "?"));
        right_keys.emplace_back(k, presetValueLabel(*s.right, k, "?"));
    }
    SplitDecorations d;
    d.x = float(s.view_x) / s.fb_scale;
    d.width = float(s.view_w) / s.fb_scale;
    d.height = float(fb_h) / s.fb_scale;
    d.divider = l.side_by_side ? -1.0f : float(l.split_x) / float(s.view_w);
    d.left_label = splitLabel(left_keys);
    d.right_label = splitLabel(right_keys);
    drawSplitDecorations(overlayDrawList(s), d);
}

bool updateSplitInspector(Renderer& renderer, WindowState& s, const FrameInput& frame) {
    auto pin = s.inspector.pinned();
    if (!pin || !s.shown_right) return false;
    const SplitLayout l = splitLayout(s.scene.compare, frame);
    const bool right_side = pin->first - frame.origin_x >= l.split_x;
    if (!right_side) renderer.prepare(s.shown, presetDir(s));
    const bool changed = s.inspector.update(renderer, right_side ? *s.shown_right : s.shown, right_side ? l.right : l.left);
    if (!right_side) renderer.prepare(*s.shown_right, presetDir(s));
    return changed;
}

void updateShownScenes(WindowState& s, double t, const FrameInput& frame) {
    const bool animation = s.scene.animation.duration > 0.0f;
    const OutputSettings& out = s.scene.output;
    const float framed = float(out.width) / float(std::max(out.height, 1));
    // Side by side, each half is framed as the headless render's half: half as wide.
    const SplitLayout l = splitLayout(s.scene.compare, frame);
    const bool halves = s.right && l.side_by_side;
    auto show = [&](const Scene& from, const FrameInput& part) {
        Scene shown = animation ? animatedScene(from, t) : from;
        const float aspect = float(part.width) / float(std::max(part.height, 1));
        shown.camera = framedCamera(shown.camera, halves ? framed * 0.5f : framed, aspect);
        return shown;
    };
    s.shown = show(s.scene, halves ? l.left : frame);
    if (s.right) s.shown_right = show(*s.right, halves ? l.right : frame);
    else s.shown_right.reset();
    s.shown_ready = true;
}

}  // namespace sp
