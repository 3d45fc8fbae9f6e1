#include "window/window_panels.h"

#include <algorithm>
#include <cfloat>
#include <filesystem>

#include <imgui.h>

#include "inspect/fragment_inspector.h"
#include "geometry/transforms.h"
#include "scene/file_material.h"
#include "ui/inspector_panel.h"
#include "ui/panels.h"
#include "ui/widgets.h"
#include "window/preset_session.h"
#include "window/split_view.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

// The Scene controls: the objects, the selected one's mesh, transform, material, textures and parallax,
// the camera, shading, lights, fog, sky, background. Returns whether the scene changed.
bool sceneControls(WindowState& s) {
    bool changed = false;
    if (ImGui::CollapsingHeader("Objects", ImGuiTreeNodeFlags_DefaultOpen)) {
        const int before = s.selected;
        changed |= drawObjectsPanel(s.scene.objects, s.selected, s.mesh_files);
        if (s.selected != before) s.outline = true, changed = true;
    }
    SceneObject* obj = selectedObject(s);
    // What the panels below change of a model's materials is the preset's from then on (file_material.h).
    if (obj) s.object_before_edit = *obj;
    const std::string which = obj ? " (" + objectLabel(*obj, size_t(s.selected)) + ")###" : "###";
    if (obj && ImGui::CollapsingHeader(("Mesh and transform" + which + "mesh").c_str(), ImGuiTreeNodeFlags_DefaultOpen))
        changed |= drawScenePanel(obj->mesh, obj->transform, s.mesh_files);
    if (obj && ImGui::CollapsingHeader(("Object" + which + "object").c_str()))
        changed |= drawObjectPanel(s.scene, *obj, size_t(s.selected));
    if (ImGui::CollapsingHeader("Camera")) {
        float distance = 0.0f;
        if (obj) distance = glm::distance(toGlm(obj->transform.translate), toGlm(s.scene.camera.position));
        changed |= drawCameraPanel(s.scene.camera, distance);
    }
    if (ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen))
        changed |= drawShadingPanel(s.scene.shading, s.scene.debug, s.scene.depth);
    if (s.scene.shading.model == ShadingModel::Custom &&
        ImGui::CollapsingHeader("Custom uniforms", ImGuiTreeNodeFlags_DefaultOpen))
        changed |= drawCustomUniformsPanel(s.uniform_widgets, s.scene.uniforms);
    if (obj && ImGui::CollapsingHeader(("Lighting: material" + which + "material").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
        // A model drawn with its own materials: what is edited here overrides them all.
        for (const auto& [label, value] : s.stats.mesh_rows)
            if (label == "materials" && obj->mesh.materials == MeshMaterials::File)
                ImGui::TextWrapped("The file's materials (%s) draw this model; a key edited here wins over "
                                   "theirs for every part.", value.c_str());
        changed |= drawMaterialPanel(obj->material);
    }
    if (s.selected_light >= 0) ImGui::SetNextItemOpen(true);
    if (ImGui::CollapsingHeader("Lighting: lights")) changed |= drawLightsPanel(s.scene.lights, s.selected_light);
    if (ImGui::CollapsingHeader("Fog")) changed |= drawFogPanel(s.scene.fog);
    if (obj && ImGui::CollapsingHeader(("Textures" + which + "textures").c_str()))
        changed |= drawTexturesPanel(s.scene, *obj, s.textures);
    if (obj && ImGui::CollapsingHeader(("Parallax" + which + "parallax").c_str()))
        changed |= drawParallaxPanel(obj->parallax);
    if (ImGui::CollapsingHeader("Sky and environment"))
        changed |= drawSkyPanel(s.scene.skybox, s.scene.environment, s.textures);
    if (ImGui::CollapsingHeader("Background")) changed |= drawBackgroundPanel(s.scene.background, s.scene.output);
    if (obj && changed) markEditedPresetKeys(s.object_before_edit, *obj);
    return changed;
}

// The tools as buttons, for the mouse and the projector (each names its key). Returns whether the scene
// changed (the gizmos and the observer are [debug] keys).
bool toolbar(WindowState& s) {
    bool changed = false;
    auto button = [](const char* label, bool on) {
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        const bool pressed = ImGui::SmallButton(label);
        if (on) ImGui::PopStyleColor();
        return pressed;
    };
    // A button per tool, wrapped to the panel's width.
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    bool first = true;
    auto next = [&](const char* label) {
        const float w = ImGui::CalcTextSize(label).x + 2.0f * ImGui::GetStyle().FramePadding.x;
        if (!first && ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + w < right) ImGui::SameLine();
        first = false;
    };
    DebugSettings& d = s.scene.debug;
    next("Inspect (I)");
    if (button("Inspect (I)", s.inspector.armed())) s.inspector.toggleArmed();
    next("Vertex (V)");
    if (button("Vertex (V)", s.vertex.armed())) s.vertex.toggleArmed();
    next("Matrices (M)");
    if (button("Matrices (M)", s.show_matrices)) s.show_matrices = !s.show_matrices;
    next("Gizmos (G)");
    if (button("Gizmos (G)", d.axes || d.light_lines)) {
        d.axes = d.light_lines = !(d.axes || d.light_lines);
        changed = true;
    }
    next("Observer (O)");
    if (button("Observer (O)", d.observer)) {
        d.observer = !d.observer;
        changed = true;
    }
    next("Magnify (Z)");
    if (button("Magnify (Z)", d.magnify >= 2)) {
        d.magnify = d.magnify ? 0 : 4;
        changed = true;
    }
    next("Split (C)");
    if (button("Split (C)", s.compare_on && !s.scene.compare.right.empty())) s.compare_on = !s.compare_on;
    next("Dock (D)");
    if (button("Dock (D)", s.docked)) s.docked = !s.docked;
    next("Keys (F1)");
    if (button("Keys (F1)", s.show_shortcuts)) s.show_shortcuts = !s.show_shortcuts;
    next("Edit shader (E)");
    if (button("Edit shader (E)", s.editor.isOpen())) s.open_editor = true;
    return changed;
}

// The Preset panel: the lesson's info, problems, the presets list, Compare, View, Stats.
bool presetContents(WindowState& s, const std::vector<Override>& overrides) {
    bool changed = false;
    if (ImGui::CollapsingHeader("Info", ImGuiTreeNodeFlags_DefaultOpen)) {
        std::string lesson;
        for (size_t i = 0; i < s.lessons.size(); ++i)
            if (s.lessons[i].preset == s.preset_path)
                lesson = "Lesson " + std::to_string(i + 1) + " of " + std::to_string(s.lessons.size()) +
                         (s.lessons[i].chapter.empty() ? "" : ": " + s.lessons[i].chapter);
        drawInfoPanel(s.scene, lesson);
    }
    if (!s.problems.empty() && ImGui::CollapsingHeader("Problems", ImGuiTreeNodeFlags_DefaultOpen))
        s.reload_all |= drawProblemsPanel(s.problems);
    if (ImGui::CollapsingHeader("Presets", ImGuiTreeNodeFlags_DefaultOpen)) {
        PresetAction a = drawPresetsPanel(s.presets);
        if (a.kind == PresetAction::ReloadAll) s.reload_all = true;
        if (a.kind == PresetAction::Load) {
            loadInto(s, a.path, overrides);
        } else if (a.kind == PresetAction::Save || a.kind == PresetAction::SaveAs) {
            std::string path = a.path;
            if (a.kind == PresetAction::SaveAs) {
                if (fs::path(path).extension() != ".toml") path += ".toml";
                if (fs::path(path).is_relative()) {
                    fs::path dir = s.preset_path.empty() ? fs::current_path() : fs::path(presetDir(s));
                    path = (dir / path).lexically_normal().string();
                }
            }
            saveTo(s, path);
        }
    }
    if (ImGui::CollapsingHeader("Compare", s.scene.compare.right.empty() ? 0 : ImGuiTreeNodeFlags_DefaultOpen))
        changed |= drawComparePanel(s);
    if (ImGui::CollapsingHeader("View")) drawViewSection(s);
    if (ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen)) drawStatsPanel(s.stats);

    return changed;
}

void inspectorContents(WindowState& s) {
    const InspectorAction a = drawInspectorPanel(InspectorView{s.inspector.armed(), s.inspector.result(), s.view_w, s.fb_h});
    if (a.arm) s.inspector.arm();
    if (a.unpin) s.inspector.unpin();
}

void vertexContents(WindowState& s) {
    const auto& p = s.vertex.picked();
    if (drawVertexPanel(s.vertex.armed(), p ? &p->trace : nullptr, p ? p->object_label : "", p ? p->frame_width : s.view_w,
                        p ? p->frame_height : s.fb_h) && !s.vertex.armed())
        s.vertex.toggleArmed();
}

void matricesContents(const WindowState& s) {
    const size_t i = size_t(std::max(s.selected, 0));
    drawMatricesPanel(matrixChain(s.scene, i, std::max(s.view_w, 1), std::max(s.fb_h, 1)),
                      i < s.scene.objects.size() ? objectLabel(s.scene.objects[i], i) : "no object");
}

// A tool's tab (the inspector's, the vertex tracer's) while the tool is active, brought forward the frame
// it becomes active; its close button closes the tool.
template <class Tool, class Contents>
void toolTab(const char* name, Tool& tool, bool& shown_last_frame, Contents contents) {
    const bool active = tool.active();
    if (active) {
        bool open = true;
        if (ImGui::BeginTabItem(name, &open, shown_last_frame ? 0 : ImGuiTabItemFlags_SetSelected)) {
            contents();
            ImGui::EndTabItem();
        }
        if (!open) tool.close();
    }
    shown_last_frame = active;
}

// The same tool as a floating panel at `pos` (pivot `pivot`), with a close button.
template <class Tool, class Contents>
void toolWindow(const char* name, Tool& tool, ImVec2 pos, ImGuiCond cond, ImVec2 pivot, ImVec2 max_size, Contents contents) {
    if (!tool.active()) return;
    ImGui::SetNextWindowPos(pos, cond, pivot);
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), max_size);
    bool open = true;
    if (ImGui::Begin(name, &open, ImGuiWindowFlags_AlwaysAutoResize)) contents();
    ImGui::End();
    if (!open) tool.close();
}

// Docked (D): one column at the left edge, full height, its panels as tabs; the view is what is left.
// On llvmpipe every pixel of a panel is CPU time, and the column's pixels are pixels the 3D view no
// longer draws. The Inspector and Matrices tabs come forward when they are opened.
bool dockedColumn(WindowState& s, const std::vector<Override>& overrides, float u) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float width = std::min(420.0f * u, 0.45f * vp->WorkSize.x);
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(width, vp->WorkSize.y), ImGuiCond_Always);
    bool changed = false;
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings;
    const bool shown = ImGui::Begin("Panels", nullptr, flags);
    if (shown) changed |= toolbar(s);
    if (shown && ImGui::BeginTabBar("panels")) {
        if (ImGui::BeginTabItem("Scene")) {
            changed |= sceneControls(s);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Preset")) {
            changed |= presetContents(s, overrides);
            ImGui::EndTabItem();
        }
        toolTab("Inspector", s.inspector, s.tab_shown.inspector, [&] { inspectorContents(s); });
        if (s.show_matrices &&
            ImGui::BeginTabItem("Matrices", &s.show_matrices, s.tab_shown.matrices ? 0 : ImGuiTabItemFlags_SetSelected)) {
            matricesContents(s);
            ImGui::EndTabItem();
        }
        s.tab_shown.matrices = s.show_matrices;
        toolTab("Vertex", s.vertex, s.tab_shown.vertex, [&] { vertexContents(s); });
        ImGui::EndTabBar();
    }
    ImGui::End();
    s.view_x = std::min(s.fb_w - 1, int(std::lround(width * s.fb_scale)));
    s.view_w = s.fb_w - s.view_x;
    return changed;
}

}  // namespace

void drawViewSection(WindowState& s) {
    ImGui::Checkbox("docked panels (D)", &s.docked);
    ui::tip("Docked: the panels in a column beside the view, which shrinks to what is left; floating: panels over "
            "the view. Remembered in window.toml.");
    static float scale = 0.0f;
    if (!ImGui::IsAnyItemActive() || scale == 0.0f) scale = s.ui_scale;
    ImGui::SliderFloat("UI scale", &scale, 0.5f, 4.0f, "%.2f");
    // Applied when the slider is let go: each scale builds the font atlas again.
    if (ImGui::IsItemDeactivatedAfterEdit()) s.ui_scale = scale;
    ui::tip("The size of the panels' text and widgets (--ui-scale S for one run); remembered in window.toml.");
}

void drawUi(WindowState& s, const std::vector<Override>& overrides) {
    // Widths fixed in pixels grow with the UI scale (--ui-scale): 13 px is ImGui's own font.
    const float u = std::max(1.0f, ImGui::GetFontSize() / 13.0f);
    bool changed = false;
    if (s.docked) {
        changed = dockedColumn(s, overrides, u);
    } else {
        // The panels fit their contents: on llvmpipe every pixel of a panel is
        // blended on the CPU, so empty panel area is frame time (docs/performance.md).
        const ImGuiWindowFlags panel = ImGuiWindowFlags_AlwaysAutoResize;
        const ImGuiViewport* vp = ImGui::GetMainViewport();
        const float max_height = std::max(100.0f, vp->WorkSize.y - 20.0f);
        ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(FLT_MAX, max_height));
        // The tools head the Scene controls (docked, the column).
        if (ImGui::Begin("Scene controls", nullptr, panel)) {
            changed |= toolbar(s);
            changed |= sceneControls(s);
        }
        ImGui::End();
        ImGui::SetNextWindowPos(ImVec2(vp->WorkSize.x - 10, 10), ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
        ImGui::SetNextWindowSizeConstraints(ImVec2(340 * u, 0), ImVec2(340 * u, max_height));
        if (ImGui::Begin("Preset", nullptr, panel)) changed |= presetContents(s, overrides);
        ImGui::End();
        // The pixel inspector, low beside the Scene controls: its height changes as its sections open, the
        // bottom stays. The vertex tracer high beside them.
        toolWindow("Inspector", s.inspector, ImVec2(440 * u, vp->WorkSize.y - 10), ImGuiCond_Always, ImVec2(0.0f, 1.0f),
                   ImVec2(560 * u, max_height), [&] { inspectorContents(s); });
        toolWindow("Vertex", s.vertex, ImVec2(440 * u, 10), ImGuiCond_FirstUseEver, ImVec2(0.0f, 0.0f),
                   ImVec2(FLT_MAX, max_height), [&] { vertexContents(s); });
        if (s.show_matrices) {
            ImGui::SetNextWindowPos(ImVec2(440 * u, 10), ImGuiCond_FirstUseEver);
            if (ImGui::Begin("Matrices", &s.show_matrices, panel)) matricesContents(s);
            ImGui::End();
        }
    }
    if (s.scene.shading.toon_levels) s.last_toon_levels = s.scene.shading.toon_levels;
    // The probe's marker on the pinned pixel.
    if (auto at = s.inspector.pinned())
        drawProbeMarker(overlayDrawList(s), (float(at->first) + 0.5f) / s.fb_scale,
                        (float(s.fb_h - 1 - at->second) + 0.5f) / s.fb_scale);
    // The traced vertex's marker, where it lands in the view.
    if (const auto& p = s.vertex.picked(); p && p->trace.clip.w > 0.0f)
        drawVertexMarker(overlayDrawList(s), (float(s.view_x) + p->trace.window.x) / s.fb_scale,
                         (float(s.fb_h) - p->trace.window.y) / s.fb_scale, p->index);
    s.dirty |= changed;
}

ImDrawList* overlayDrawList(const WindowState& s) {
    const bool dialog = s.show_shortcuts || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
    return dialog ? ImGui::GetBackgroundDrawList() : ImGui::GetForegroundDrawList();
}

}  // namespace sp
