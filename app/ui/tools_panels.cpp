// Presets, Stats and Problems: the panels about the program rather than the scene.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/panels.h"
#include "ui/widgets.h"
#include "ui/shown_text.h"

namespace sp {

PresetAction drawPresetsPanel(PresetsView& v) {
    PresetAction action;
    ImGui::TextDisabled("%s", v.current.empty() ? "(no preset file)" : v.current.c_str());
    if (ImGui::BeginListBox("##presets", ImVec2(-FLT_MIN, 8 * ImGui::GetTextLineHeightWithSpacing()))) {
        for (const std::string& f : v.files) {
            std::string name = std::filesystem::path(f).filename().string();
            if (ImGui::Selectable(name.c_str(), f == v.current)) action = {PresetAction::Load, f};
            ui::tip(f.c_str());
        }
        ImGui::EndListBox();
    }
    ImGui::BeginDisabled(v.current.empty());
    if (ImGui::Button("Save")) action = {PresetAction::Save, v.current};
    ImGui::EndDisabled();
    ui::tip("Write the current state over the opened preset (temporary file + rename).");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
    ImGui::InputTextWithHint("##saveas", "new_preset.toml", &v.save_as_name);
    ImGui::SameLine();
    ImGui::BeginDisabled(v.save_as_name.empty());
    if (ImGui::Button("Save as")) action = {PresetAction::SaveAs, v.save_as_name};
    ImGui::EndDisabled();
    ui::tip("Write the current state as a new preset beside the opened one.");
    if (!v.message.empty()) {
        const ImVec4 colour = v.message_is_error ? ImVec4(1.0f, 0.4f, 0.4f, 1.0f) : ImVec4(0.6f, 1.0f, 0.6f, 1.0f);
        ImGui::PushStyleColor(ImGuiCol_Text, colour);
        ImGui::TextWrapped("%s", shownText(v.message).c_str());
        ImGui::PopStyleColor();
    }
    if (ImGui::Button("Reload all (F5)")) action = {PresetAction::ReloadAll, {}};
    ui::tip("Rebuild every shader and reload the mesh from disk (they also reload by themselves when saved).");
    return action;
}

void drawStatsPanel(const StatsView& s) {
    std::vector<float> ms(s.frame_ms.begin(), s.frame_ms.end());
    float mean = ms.empty() ? 0.0f : std::accumulate(ms.begin(), ms.end(), 0.0f) / float(ms.size());
    ImGui::Text("%.2f ms/frame  %.1f FPS", mean, mean > 0.0f ? 1000.0f / mean : 0.0f);
    if (!ms.empty()) {
        // Twice the mean: a compile stall does not flatten the rest of the graph.
        ImGui::PlotLines("##frametimes", ms.data(), int(ms.size()), 0, "frame time (ms)", 0.0f, std::max(2.0f * mean, 1.0f),
                         ImVec2(ImGui::GetContentRegionAvail().x, 60.0f));
    }
    ImGui::Text("%s: %zu triangles, %zu vertices%s", s.object.c_str(), s.triangles, s.vertices,
                s.instances > 1 ? (" x " + std::to_string(s.instances) + " instances").c_str() : "");
    ImGui::TextDisabled("%zu object%s in the scene, %d draw call%s a frame", s.objects, s.objects == 1 ? "" : "s",
                        s.draw_calls, s.draw_calls == 1 ? "" : "s");
    ImGui::TextWrapped("program: %s", s.program.c_str());
    if (!s.mesh_rows.empty() && ImGui::TreeNodeEx("Mesh inspector", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (ImGui::BeginTable("mesh", 2, ImGuiTableFlags_SizingFixedFit)) {
            for (const auto& [label, value] : s.mesh_rows) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextDisabled("%s", shownText(label).c_str());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(value.c_str());
            }
            ImGui::EndTable();
        }
        ImGui::TreePop();
    }
    ImGui::TextWrapped("%s", shownText(s.renderer).c_str());
}

bool drawLoadingOverlay(const LoadingView& v) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y - 20.0f),
                            ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(420.0f, 0.0f));
    bool cancel = false;
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize;
    if (ImGui::Begin("Loading", nullptr, flags)) {
        ImGui::Text("Loading %s%s", v.file.c_str(), v.loads > 1 ? (" (+" + std::to_string(v.loads - 1) + " more)").c_str() : "");
        char overlay[64];
        if (v.fraction >= 0.0f) std::snprintf(overlay, sizeof overlay, "%s %d%%", v.phase.c_str(), int(v.fraction * 100.0f));
        else std::snprintf(overlay, sizeof overlay, "%s ...", v.phase.c_str());
        // An unknown share shows as a bar that sweeps with time.
        const float shown = v.fraction >= 0.0f ? v.fraction : 0.1f + 0.8f * float(std::fmod(v.seconds, 1.0));
        ImGui::ProgressBar(shown, ImVec2(-1.0f, 0.0f), overlay);
        ImGui::TextDisabled("%.1f s - the last mesh draws until this one is ready", v.seconds);
        cancel = ImGui::Button("Cancel (Esc)");
    }
    ImGui::End();
    return cancel;
}

bool drawProblemsPanel(const std::vector<Problem>& problems) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.45f, 1.0f));
    for (const Problem& p : problems) {
        ImGui::TextWrapped("%s", shownText(p.text).c_str());
        if (!p.source_line.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.85f, 0.85f, 0.85f, 1.0f));
            ImGui::TextWrapped("    %s", p.source_line.c_str());
            ImGui::PopStyleColor();
        }
    }
    ImGui::PopStyleColor();
    if (!problems.empty()) ImGui::TextDisabled("the last good program and mesh keep drawing;\na missing texture shows as a magenta-black checker");
    bool reload = ImGui::Button("Reload all (F5)");
    ui::tip("Rebuild every shader and reload the mesh from disk.");
    return reload;
}

bool drawCustomUniformsPanel(const std::vector<UniformWidget>& widgets, std::map<std::string, UniformValue>& values) {
    bool c = false;
    if (widgets.empty()) ImGui::TextDisabled("the custom shaders have no uniforms of their own");
    for (const UniformWidget& w : widgets) {
        UniformValue& u = values[w.name];
        if (u.values.size() != size_t(w.components)) {
            u.values.assign(w.defaults.begin(), w.defaults.end());
            u.values.resize(size_t(w.components), 0.0);
        }
        float v[4] = {0, 0, 0, 0};
        for (int i = 0; i < w.components; ++i) v[i] = float(u.values[size_t(i)]);
        bool changed = false;
        if (w.kind == UniformWidget::Bool) {
            bool b = v[0] != 0.0f;
            changed = ImGui::Checkbox(w.name.c_str(), &b);
            v[0] = b ? 1.0f : 0.0f;
            u.is_bool = true;
        } else if (w.kind == UniformWidget::Int) {
            int i = int(std::lround(v[0]));
            changed = ImGui::SliderInt(w.name.c_str(), &i, int(w.min), int(w.max));
            v[0] = float(i);
        } else if (w.color && w.components == 3) {
            changed = ImGui::ColorEdit3(w.name.c_str(), v);
        } else if (w.color && w.components == 4) {
            changed = ImGui::ColorEdit4(w.name.c_str(), v);
        } else if (w.components == 1) {
            changed = ImGui::SliderFloat(w.name.c_str(), v, w.min, w.max);
        } else {
            changed = ImGui::SliderScalarN(w.name.c_str(), ImGuiDataType_Float, v, w.components, &w.min, &w.max);
        }
        if (changed) {
            for (int i = 0; i < w.components; ++i) u.values[size_t(i)] = double(v[i]);
            c = true;
        }
        ui::tip("A uniform of the custom shader; range and default from its `// ui: MIN MAX DEFAULT` comment.\n"
                "Saved in the preset under [uniforms].");
    }
    return c;
}

void drawShortcutsWindow(bool* open) {
    static const char* const kKeys[][2] = {
        {"1 / 2 / 3", "flat / Gouraud / Phong shading"},
        {"T", "toon shading on / off"},
        {"W", "wireframe"},
        {"F", "fog on / off"},
        {"R", "reset the camera to the preset's"},
        {"H", "hide / show the panels"},
        {"I, then a click", "pin the pixel inspector on that pixel"},
        {"V, then a click", "trace the nearest vertex through local, world, eye, clip, NDC, window"},
        {"M", "the Matrices panel"},
        {"G", "gizmos: world axes and a line from each light to the selected object"},
        {"O", "the observer view: the camera's frustum seen from outside"},
        {"D", "panels docked beside the view / floating over it"},
        {"Space", "[animation]: pause / play"},
        {", .", "[animation]: one frame back / forward"},
        {"C", "the split view of the preset's [compare] on / off"},
        {"Z", "the magnifier under the cursor"},
        {"PgDn / PgUp", "next / previous lesson (presets/lessons.txt)"},
        {"F5", "reload every shader, mesh and texture"},
        {"F12", "screenshot of the 3D view"},
        {"Ctrl+S", "save the open preset"},
        {"Esc", "cancel a model load; else quit (asking first about unsaved changes)"},
        {"F1", "this list"},
        {"E", "the shader editor: the selected object's shaders on screen, Ctrl+S to save and see them"},
        {"left drag", "orbit (on the split's divider: move it)"},
        {"right / middle drag", "pan"},
        {"wheel", "zoom"},
        {"click", "select the object (or light marker) under the cursor"},
    };
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f),
                            ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Shortcuts", open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
            for (const auto& k : kKeys) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextUnformatted(k[0]);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(k[1]);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace sp
