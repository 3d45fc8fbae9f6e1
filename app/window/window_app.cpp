#include "window/window_app.h"

#include <algorithm>
#include <cmath>
#include <cfloat>
#include <chrono>
#include <ctime>
#include <deque>
#include <filesystem>
#include <iostream>
#include <set>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "core/atomic_file.h"
#include "headless/headless_runner.h"
#include "io/file_listing.h"
#include "io/image_loader.h"
#include "io/file_watcher.h"
#include "io/png_writer.h"
#include "io/resource_paths.h"
#include "platform/glfw_window.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"
#include "render/texture_previews.h"
#include "render/transforms.h"
#include "scene/file_material.h"
#include "ui/orbit_camera.h"
#include "ui/inspector_panel.h"
#include "ui/split_overlay.h"
#include "ui/panels.h"
#include "window/inspector_tool.h"
#include "window/magnifier.h"
#include "io/lesson_list.h"
#include "window/ui_layer.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

// Dear ImGui keeps its layout in an ini file: in the user's config folder,
// never in the project tree.
std::string imguiIniPath() {
    fs::path dir;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) dir = xdg;
    else if (const char* home = std::getenv("HOME"); home && *home) dir = fs::path(home) / ".config";
    else return {};
    dir /= "shader-playground";
    std::error_code ec;
    fs::create_directories(dir, ec);
    return ec ? std::string() : (dir / "imgui.ini").string();
}

std::string timestampedName() {
    std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "playground-%Y%m%d-%H%M%S.png", std::localtime(&now));
    return buf;
}

// Everything the window keeps between frames, apart from the scene itself.
struct WindowState {
    Scene scene;
    Scene loaded;             // as the preset file said: R resets the camera to loaded.camera
    std::string preset_path;  // "" when none
    PresetLocations preset_locations;  // where the loaded preset said each key, for asset errors
    int last_toon_levels = 4; // what T turns toon shading back on to
    SceneObject object_before_edit;  // the selected object as the panels found it this frame
    bool show_ui = true;
    bool dirty = true;        // the renderer must reconcile with the scene
    PresetsView presets;
    StatsView stats;          // what the Stats panel shows: a snapshot of `live`, 4 times a second
    StatsView live;
    double stats_shown_at = -1.0;
    std::vector<Problem> problems;
    std::vector<UniformWidget> uniform_widgets;  // of the custom program, if any
    bool reload_all = false;                     // F5 or the button
    std::vector<std::string> mesh_files;
    TexturesView textures;                     // what the Textures panel shows of the loaded textures
    std::vector<MipLevelCopy> mip_copies;      // the preview slot's levels, for the panel
    unsigned mip_copies_of = 0;                // the GL texture they were copied from
    uint64_t textures_generation = ~0ull;      // TextureSet::generation() the view was filled from
    int last_fb_w = 0, last_fb_h = 0;          // a resize keeps the loop drawing
    int selected = 0;                          // the object the panels edit and the view outlines
    int selected_light = -1;                   // the light a marker click chose
    bool outline = false;                      // the selection is outlined: after a pick or a choice in Objects
    size_t textures_of = ~size_t(0);           // the object the Textures view was filled from
    InspectorTool inspector;                   // I, then a click: the pixel inspector (inspector_tool.h)
    bool show_matrices = false;                // M: the Matrices panel of the selected object
    int fb_w = 0, fb_h = 0;                    // the frame's size, for the panels that show its numbers
    float fb_scale = 1.0f;                     // framebuffer pixels per window unit
    // [compare]: the split view (C toggles it). The right-hand scene is the preset's with compare.right
    // applied, made again whenever the scene changes.
    bool compare_on = true;
    std::optional<Scene> right;                // null: no split to draw (none asked for, or it is invalid)
    std::optional<Scene> right_of;             // the scene `right` was made from
    std::string compare_error;                 // why `right` could not be made
    bool divider_drag = false;                 // the divider follows the mouse
    std::vector<Lesson> lessons;               // presets/lessons.txt: PgDn / PgUp walk it
    int lesson_step = 0;                       // +1 / -1: go to the next / previous lesson this frame
    bool show_shortcuts = false;               // F1
    struct {
        bool down = false;                     // the left button was pressed over the view, not a panel
        double x = 0, y = 0;                   // where it was pressed (window coordinates)
    } click;
};

// The selected object, or null when the scene has none.
SceneObject* selectedObject(WindowState& s) {
    if (s.scene.objects.empty()) return nullptr;
    s.selected = std::clamp(s.selected, 0, int(s.scene.objects.size()) - 1);
    return &s.scene.objects[size_t(s.selected)];
}

std::string presetDir(const WindowState& s) {
    return s.preset_path.empty() ? std::string() : fs::path(s.preset_path).parent_path().string();
}

// Loads a preset into the state; on error the scene is left as it was.
bool loadInto(WindowState& s, const std::string& given, const std::vector<Override>& overrides) {
    // Absolute, so that it compares with the paths the file watcher reports.
    const std::string path = fs::absolute(given).lexically_normal().string();
    try {
        PresetLocations where;
        Scene scene = loadPresetFile(path, overrides, &where);
        s.preset_locations = std::move(where);
        s.scene = scene;
        s.loaded = scene;
        s.preset_path = path;
        s.presets.current = path;
        s.presets.message = "loaded " + path;
        s.presets.message_is_error = false;
        s.dirty = true;
        return true;
    } catch (const PresetError& e) {
        s.presets.message = e.what();
        s.presets.message_is_error = true;
        return false;
    }
}

// Writes the scene as a preset: temporary file + rename, so a failed save leaves the old file whole.
void saveTo(WindowState& s, const std::string& path) {
    try {
        savePresetFile(s.scene, path);
        s.preset_path = s.presets.current = path;
        s.loaded = s.scene;
        s.presets.message = "saved " + path;
        s.presets.message_is_error = false;
        if (std::find(s.presets.files.begin(), s.presets.files.end(), path) == s.presets.files.end())
            s.presets.files.push_back(path);
    } catch (const std::exception& e) {
        s.presets.message = e.what();
        s.presets.message_is_error = true;
    }
}

void handleKeys(WindowState& s, const std::vector<KeyPress>& keys, bool imgui_wants_keyboard, GlfwWindow& window,
                bool& screenshot_requested) {
    if (imgui_wants_keyboard) return;
    for (auto [key, mods] : keys) {
        ShadingSettings& sh = s.scene.shading;
        if (mods & GLFW_MOD_CONTROL) {
            if (key == GLFW_KEY_S && !s.preset_path.empty()) saveTo(s, s.preset_path);
            continue;
        }
        switch (key) {
            case GLFW_KEY_1: sh.model = ShadingModel::Flat; break;
            case GLFW_KEY_2: sh.model = ShadingModel::Gouraud; break;
            case GLFW_KEY_3: sh.model = ShadingModel::Phong; break;
            case GLFW_KEY_T:
                if (sh.toon_levels) s.last_toon_levels = sh.toon_levels;
                sh.toon_levels = sh.toon_levels ? 0 : s.last_toon_levels;
                break;
            case GLFW_KEY_W: sh.wireframe = !sh.wireframe; break;
            case GLFW_KEY_F: s.scene.fog.enabled = !s.scene.fog.enabled; break;
            case GLFW_KEY_R: s.scene.camera = s.loaded.camera; break;
            case GLFW_KEY_H: s.show_ui = !s.show_ui; continue;
            case GLFW_KEY_I: s.inspector.toggleArmed(); continue;
            case GLFW_KEY_M: s.show_matrices = !s.show_matrices; continue;
            case GLFW_KEY_C: s.compare_on = !s.compare_on; continue;
            case GLFW_KEY_Z: s.scene.debug.magnify = s.scene.debug.magnify ? 0 : 4; break;
            case GLFW_KEY_PAGE_DOWN: s.lesson_step = 1; continue;
            case GLFW_KEY_F1: s.show_shortcuts = !s.show_shortcuts; continue;
            case GLFW_KEY_PAGE_UP: s.lesson_step = -1; continue;
            case GLFW_KEY_F12: screenshot_requested = true; continue;
            case GLFW_KEY_F5: s.reload_all = true; continue;
            case GLFW_KEY_ESCAPE: window.requestClose(); continue;
            default: continue;
        }
        s.dirty = true;
    }
}

// The folders under assets/ (one level down from any folder) holding cube map faces.
std::vector<std::string> skyboxFolders(const std::string& assets) {
    std::vector<std::string> out;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(assets, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        if (!it->is_directory(ec) || it.depth() > 2) continue;
        if (isCubeMapFolder(it->path().string())) out.push_back(fs::relative(it->path(), assets, ec).string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Fills the Textures panel's view when the renderer's textures changed; returns whether they did.
bool fillTexturesView(WindowState& s, const Renderer& renderer) {
    const TextureSet* set = renderer.textures(size_t(std::max(s.selected, 0)));
    if (!set) return false;
    const TextureSet& ts = *set;
    if (ts.generation() == s.textures_generation && s.textures_of == size_t(s.selected)) return false;
    s.textures_generation = ts.generation();
    s.textures_of = size_t(s.selected);
    s.textures.max_anisotropy = renderer.maxAnisotropy();
    for (int i = 0; i < 4; ++i) {
        TextureSlotView& v = s.textures.slots[i];
        v = TextureSlotView{};
        if (const GpuTexture* t = ts.slot(TextureRole(i))) {
            v.texture = t->texture.id();
            v.width = t->width;
            v.height = t->height;
            v.levels = t->levels;
            v.error = t->error;
        }
    }
    s.mip_copies_of = 0;  // the slot may hold another texture under the same name: copy again
    return true;
}

// Copies the preview slot's mip levels when it shows another texture than last time.
// Returns whether it did (the UI layer must then re-render: new textures may reuse old names).
bool refreshMipChain(WindowState& s, const Renderer& renderer) {
    const int slot = std::clamp(s.textures.preview_slot, 0, 3);
    const TextureSet* set = renderer.textures(size_t(std::max(s.selected, 0)));
    const GpuTexture* t = set ? set->slot(TextureRole(slot)) : nullptr;
    const unsigned id = t ? t->texture.id() : 0;
    if (id == s.mip_copies_of && (id == 0 || !s.mip_copies.empty())) return false;
    s.mip_copies = t ? copyMipLevels(*t) : std::vector<MipLevelCopy>{};
    s.mip_copies_of = id;
    s.textures.mip_chain.clear();
    for (const MipLevelCopy& c : s.mip_copies) s.textures.mip_chain.push_back({c.texture.id(), c.width, c.height});
    return true;
}

// The Stats panel's mesh inspector rows, from what the renderer measured when it loaded the mesh.
std::vector<std::pair<std::string, std::string>> inspectorRows(const MeshInfo* m) {
    if (!m) return {};
    auto count = [](size_t n) { return std::to_string(n); };
    auto ms = [](double s) {
        char b[32];
        std::snprintf(b, sizeof b, "%.1f ms", s * 1000.0);
        return std::string(b);
    };
    auto yes = [](bool b) { return b ? std::string("file") : std::string("computed"); };
    const MeshReport& r = m->report;
    const glm::vec3 size = (r.bounds_max - r.bounds_min) / m->fit.scale;
    char box[96];
    std::snprintf(box, sizeof box, "%.4g x %.4g x %.4g", size.x, size.y, size.z);
    std::vector<std::pair<std::string, std::string>> rows = {
        {"vertices", count(r.vertices)},
        {"triangles", count(r.triangles)},
        {"bounding box", box},
        {"boundary edges", count(r.boundary_edges)},
        {"non-manifold edges", count(r.non_manifold_edges)},
        {"degenerate triangles", count(r.degenerate_triangles)},
        {"duplicated positions", count(r.duplicated_positions)},
    };
    if (!m->path.empty()) {
        rows.push_back({"normals", yes(m->origin.normals)});
        rows.push_back({"uvs", m->origin.uvs ? "file" : "none"});
        rows.push_back({"colours", m->origin.colors ? "file" : "none"});
        std::string materials;
        for (const std::string& name : m->materials) materials += (materials.empty() ? "" : ", ") + name;
        if (!materials.empty()) rows.push_back({"materials", materials});
    }
    rows.push_back({"import", ms(m->phases.import)});
    rows.push_back({"normals / fit", ms(m->phases.normals)});
    rows.push_back({"tangents", ms(m->phases.tangents)});
    rows.push_back({"upload", ms(m->phases.upload)});
    return rows;
}

// The split view's right-hand scene, made again when the scene changed: the scene as a preset, read back
// with compare.right on top (every key checked as --set checks it).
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

// The split view's layout in framebuffer pixels: where the right side starts and each side's frame.
struct SplitLayout {
    bool side_by_side = false;
    int split_x = 0;             // the first column of the right side
    FrameInput left, right;
};
SplitLayout splitLayout(const Scene& scene, int fb_w, int fb_h, const FrameInput& base) {
    SplitLayout l;
    l.side_by_side = scene.compare.mode == CompareMode::SideBySide;
    l.left = l.right = base;
    if (l.side_by_side) {
        l.split_x = fb_w / 2;
        l.left.width = l.split_x;
        l.right.width = fb_w - l.split_x;
        l.right.origin_x = l.split_x;
    } else {
        l.split_x = std::clamp(int(std::lround(scene.compare.divider * float(fb_w))), 1, std::max(1, fb_w - 1));
    }
    l.left.height = l.right.height = fb_h;
    return l;
}

// The Compare panel: the keys the right-hand side changes, each removable, and one to add.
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
    if (!s.compare_error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", s.compare_error.c_str());
    return changed;
}

void drawUi(WindowState& s, const std::vector<Override>& overrides) {
    // The panels fit their contents: on llvmpipe every pixel of a panel is
    // blended on the CPU, so empty panel area is frame time (docs/performance.md).
    const ImGuiWindowFlags panel = ImGuiWindowFlags_AlwaysAutoResize;
    const float max_height = std::max(100.0f, ImGui::GetMainViewport()->WorkSize.y - 20.0f);
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(FLT_MAX, max_height));
    bool changed = false;
    if (ImGui::Begin("Scene controls", nullptr, panel)) {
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
    }
    ImGui::End();
    if (s.scene.shading.toon_levels) s.last_toon_levels = s.scene.shading.toon_levels;

    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkSize.x - 10, 10), ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
    // Widths fixed in pixels grow with the UI scale (--ui-scale): 13 px is ImGui's own font.
    const float u = std::max(1.0f, ImGui::GetFontSize() / 13.0f);
    ImGui::SetNextWindowSizeConstraints(ImVec2(340 * u, 0), ImVec2(340 * u, max_height));
    if (ImGui::Begin("Preset", nullptr, panel)) {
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
        if (ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen)) drawStatsPanel(s.stats);
    }
    ImGui::End();

    // The pixel inspector, low on the left, while armed or pinned; its marker on the pinned pixel.
    if (s.inspector.armed() || s.inspector.pinned()) {
        // Beside the Scene controls, low: its height changes as its sections open, the bottom stays.
        ImGui::SetNextWindowPos(ImVec2(440 * u, vp->WorkSize.y - 10), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
        ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(560 * u, max_height));
        bool open = true;
        if (ImGui::Begin("Inspector", &open, panel)) {
            const InspectorAction a =
                drawInspectorPanel(InspectorView{s.inspector.armed(), s.inspector.result(), s.fb_w, s.fb_h});
            if (a.arm) s.inspector.arm();
            if (a.unpin) s.inspector.unpin();
        }
        ImGui::End();
        if (!open) {
            s.inspector.unpin();
            if (s.inspector.armed()) s.inspector.toggleArmed();
        }
        if (auto at = s.inspector.pinned())
            drawProbeMarker(ImGui::GetForegroundDrawList(), (float(at->first) + 0.5f) / s.fb_scale,
                            (float(s.fb_h - 1 - at->second) + 0.5f) / s.fb_scale);
    }
    if (s.show_matrices) {
        ImGui::SetNextWindowPos(ImVec2(440 * u, 10), ImGuiCond_FirstUseEver);
        if (ImGui::Begin("Matrices", &s.show_matrices, panel)) {
            const size_t i = size_t(std::max(s.selected, 0));
            drawMatricesPanel(matrixChain(s.scene, i, std::max(s.fb_w, 1), std::max(s.fb_h, 1)),
                              i < s.scene.objects.size() ? objectLabel(s.scene.objects[i], i) : "no object");
        }
        ImGui::End();
    }
    s.dirty |= changed;
}

}  // namespace

int runWindow(const WindowAppOptions& opt, const ResourceDirs& dirs) {
    WindowState s;
    s.show_ui = !opt.hide_ui;
    const std::string first = opt.preset.empty() ? (fs::path(dirs.presets) / "default.toml").string() : opt.preset;
    if (!loadInto(s, first, opt.overrides)) {
        std::cerr << s.presets.message << "\n";
        return kExitBadInput;
    }
    // Saves killed half-way by an earlier run leave temporaries beside their targets.
    removeStaleTemporaries(presetDir(s));
    if (fs::path(presetDir(s)) != fs::path(dirs.presets)) removeStaleTemporaries(dirs.presets);
    if (!opt.screenshot.empty()) {
        try {
            checkWritableTarget(opt.screenshot);
        } catch (const WriteRefused& e) {
            std::cerr << "playground: --screenshot " << e.what() << "\n";
            return kExitBadInput;
        }
    }

    std::unique_ptr<GlfwWindow> window;
    try {
        window = std::make_unique<GlfwWindow>(WindowOptions{1280, 720, "Shader Playground", opt.vsync});
    } catch (const NoDisplayError& e) {
        std::cerr << "playground: " << e.what() << "; to render without a window use --headless --preset FILE "
                  << "--out IMAGE.png\n";
        return kExitBadInput;
    } catch (const EnvironmentError& e) {
        std::cerr << "playground: " << e.what() << "\n";
        return kExitEnvironment;
    }

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    const std::string ini = imguiIniPath();
    ImGui::GetIO().IniFilename = ini.empty() ? nullptr : ini.c_str();
    ImGui::StyleColorsDark();
    UiLayer::setOpaqueStyle(ImGui::GetStyle());
    {
        // Classroom mode: --ui-scale S, else the monitor's content scale. Above 1 the font atlas is built
        // at that size from DejaVu Sans (sharp, with Greek letters), not ImGui's 13-pixel bitmap font
        // scaled up, and every size of the style grows with it.
        const float scale = std::clamp(opt.ui_scale > 0.0f ? opt.ui_scale : window->contentScale(), 0.5f, 4.0f);
        const char* dejavu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
        std::error_code ec;
        if (std::fabs(scale - 1.0f) > 0.01f && fs::is_regular_file(dejavu, ec)) {
            static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2070, 0x209F, 0x2200, 0x22FF, 0};
            ImGui::GetIO().Fonts->AddFontFromFileTTF(dejavu, std::round(14.0f * scale), nullptr, ranges);
            ImGui::GetStyle().ScaleAllSizes(scale);
            std::cerr << "ui scale " << scale << " (DejaVu Sans " << std::round(14.0f * scale) << " px)\n";
        } else if (std::fabs(scale - 1.0f) > 0.01f) {
            ImGui::GetIO().FontGlobalScale = scale;  // no DejaVu: ImGui's own font, scaled (blurred)
            ImGui::GetStyle().ScaleAllSizes(scale);
        }
    }
    ImGui_ImplGlfw_InitForOpenGL(window->handle(), true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    int exit_code = kExitOk;
    {
        // Model files are uploaded on their loading thread, through a context sharing the window's
        // (made before the renderer, so that it outlives the renderer's threads).
        std::unique_ptr<SharedUploadContext> upload_context = window->createUploadContext();
        Renderer renderer({dirs.shaders, dirs.assets}, opt.model_limits);
        renderer.setAnalyzeMeshes(true);  // the Stats panel's mesh inspector
        renderer.setAsyncLoads(true);     // model files load off the frame loop
        if (upload_context) renderer.setUploadContext(upload_context.get());
        else std::cerr << "playground: no shared GL context; large models upload in slices between frames\n";
        uint64_t settled_frames = 0;      // frames drawn with no load under way: what --frames counts
        std::vector<double> load_frame_ms;  // frame times while a load is under way
        double slowest_load_frame = 0.0;
        std::string slowest_load_phase;     // the load's phase during the slowest of them
        bool was_loading = false;
        // A saved shader that loops forever must not replace the program drawing now.
        renderer.enableProgramTrials(2.0);
        std::unique_ptr<OffscreenTarget> target;
        Magnifier magnifier;
        s.live.renderer = window->description();
        // Panels change rarely; the layer re-renders them only when they do.
        std::unique_ptr<UiLayer> ui_layer;
        try {
            ui_layer = std::make_unique<UiLayer>(dirs.shaders);
        } catch (const std::exception& e) {
            std::cerr << "playground: " << e.what() << "\n";
            return kExitBadInput;
        }
        s.presets.files = listFiles({dirs.presets, presetDir(s)}, {".toml"}, false);
        {
            const std::string list = (fs::path(dirs.presets) / "lessons.txt").string();
            std::error_code ec;
            if (fs::exists(list, ec)) {
                try {
                    s.lessons = readLessonList(list);
                } catch (const std::exception& e) {
                    std::cerr << "playground: " << e.what() << "\n";
                }
            }
        }
        s.mesh_files = listFiles({dirs.assets}, {".obj", ".ply", ".stl", ".off", ".gltf", ".glb", ".fbx", ".dae", ".3ds"}, true);
        s.textures.image_files = listFiles({dirs.assets}, imageFileExtensions(), true);
        s.textures.skybox_dirs = skyboxFolders(dirs.assets);
        bool screenshot_requested = false;
        std::set<std::string> reported;  // problems already printed
        struct {
            bool pending = false;
            FileWatcher::Clock::time_point event, taken, built;
        } timing;  // of the reload in flight, for --log-reload-timing
        std::vector<double> swap_intervals;  // for --log-frame-times
        FileWatcher::Clock::time_point last_swap;
        std::unique_ptr<FileWatcher> watcher;
        try {
            watcher = std::make_unique<FileWatcher>();
            watcher->setWakeup([] { glfwPostEmptyEvent(); });
        } catch (const std::exception& e) {
            std::cerr << "playground: live reload is off: " << e.what() << "\n";
        }
        double last_cursor_x = 0, last_cursor_y = 0;
        window->cursorPosition(last_cursor_x, last_cursor_y);
        double last_time = window->time();
        std::string title;
        // Rendering on demand: when nothing moves (no input for a second, no
        // program reading `time`, nothing to reload), the loop sleeps until an
        // event instead of drawing the same frame again. On llvmpipe every frame
        // is CPU time, and a saved shader is then drawn the moment its change is
        // taken, not after a frame in progress. The watcher's reader thread
        // wakes the loop (glfwPostEmptyEvent); --frames and --log-frame-times
        // draw continuously, as they count frames.
        double active_until = window->time() + 1.0;
        bool waited = false;
        for (uint64_t frame = 0; !window->shouldClose(); ++frame) {
            const LoadingStatus loading = renderer.loading();
            // While a model loads the loop keeps drawing (the progress bar moves), at most 30 times a
            // second: on 2 cores every frame llvmpipe draws is CPU the load does not get. Input wakes it.
            const bool must_draw = opt.frames > 0 || opt.log_frame_times || renderer.animated();
            const bool continuous = must_draw || loading.active;
            waited = !continuous && !s.dirty && !s.reload_all && window->time() >= active_until;
            const double load_pause = loading.active && !must_draw ? 1.0 / 30.0 - (window->time() - last_time) : 0.0;
            if (waited) window->waitEvents(watcher && watcher->hasPending() ? 0.002 : 0.5);
            else if (load_pause > 0.0) window->waitEvents(load_pause);
            else window->pollEvents();
            InputEvents input = window->takeInput();
            // Live reload, first thing after waking: what changed on disk since the last frame, settled.
            if (watcher) {
                std::set<std::string> changed;
                auto settled = watcher->takeSettled(FileWatcher::Clock::now());
                if (!settled.empty()) {
                    timing.pending = true;
                    timing.event = settled.front().first_event;
                    timing.taken = FileWatcher::Clock::now();
                }
                for (const FileWatcher::Change& c : settled) {
                    std::cerr << "reload: " << c.path << (c.exists ? "" : " (gone)") << "\n";
                    if (c.path == s.preset_path) {
                        if (c.exists) loadInto(s, s.preset_path, opt.overrides);
                        else s.presets.message = s.preset_path + ": the preset file is gone; the scene stays";
                    } else {
                        changed.insert(c.path);
                    }
                }
                if (!changed.empty() && renderer.reloadChanged(changed)) s.dirty = true;
            }
            ImGuiIO& io = ImGui::GetIO();

            // Camera: drags and scroll that ImGui does not want.
            // A left click (press and release within 3 pixels, not over a panel) selects what is under it.
            // From the button events: a quick click starts and ends between two frames.
            bool clicked = false;
            for (const MouseButtonEvent& b : input.mouse_buttons) {
                if (b.pressed) {
                    // A drag moves the camera by the motion since the press, not by where the cursor was before.
                    last_cursor_x = b.x;
                    last_cursor_y = b.y;
                }
                if (b.button != GLFW_MOUSE_BUTTON_LEFT) continue;
                if (b.pressed && s.right && s.scene.compare.mode == CompareMode::Split && !io.WantCaptureMouse &&
                    std::fabs(b.x - double(s.scene.compare.divider) * double(s.fb_w) / double(s.fb_scale)) <= 6.0) {
                    s.divider_drag = true;  // a press on the divider drags it, it neither orbits nor picks
                    continue;
                }
                if (!b.pressed && s.divider_drag) {
                    // Released: the divider stays where the button came up (a quick drag ends within one frame).
                    if (s.fb_w > 0)
                        s.scene.compare.divider = std::clamp(float(b.x) * s.fb_scale / float(s.fb_w), 0.05f, 0.95f);
                    s.divider_drag = false;
                    s.dirty = true;
                    continue;
                }
                if (b.pressed) {
                    s.click = {!io.WantCaptureMouse, b.x, b.y};
                } else if (s.click.down) {
                    s.click.down = false;
                    if (std::fabs(b.x - s.click.x) <= 3.0 && std::fabs(b.y - s.click.y) <= 3.0) clicked = true;
                }
            }
            double cx, cy;
            window->cursorPosition(cx, cy);
            float dx = float(cx - last_cursor_x), dy = float(cy - last_cursor_y);
            last_cursor_x = cx;
            last_cursor_y = cy;
            int fb_w = 0, fb_h = 0;
            window->framebufferSize(fb_w, fb_h);
            if (s.divider_drag && s.fb_w > 0) {
                s.scene.compare.divider = std::clamp(float(cx) * window->framebufferScale() / float(s.fb_w), 0.05f, 0.95f);
                s.dirty = true;
            } else if (!io.WantCaptureMouse) {
                const float scale = window->framebufferScale();
                if (window->mouseButtonDown(GLFW_MOUSE_BUTTON_LEFT) && (dx || dy)) {
                    orbitCamera(s.scene.camera, dx, dy);
                    s.dirty = true;
                } else if ((window->mouseButtonDown(GLFW_MOUSE_BUTTON_RIGHT) ||
                            window->mouseButtonDown(GLFW_MOUSE_BUTTON_MIDDLE)) && (dx || dy)) {
                    panCamera(s.scene.camera, dx * scale, dy * scale, float(fb_h));
                    s.dirty = true;
                }
                if (input.scroll != 0.0) {
                    zoomCamera(s.scene.camera, float(input.scroll));
                    s.dirty = true;
                }
            }
            s.fb_w = fb_w;
            s.fb_h = fb_h;
            s.fb_scale = window->framebufferScale();
            if (clicked && fb_w > 0 && fb_h > 0 && s.inspector.armed()) {
                // An armed inspector takes the click: the probe is pinned there instead of a selection.
                const float scale = window->framebufferScale();
                s.inspector.pin(int(s.click.x * scale), fb_h - 1 - int(s.click.y * scale));
                clicked = false;
                active_until = window->time() + 1.0;
            }
            if (clicked && fb_w > 0 && fb_h > 0) {
                // The ID buffer at the click: framebuffer pixels, counted from the bottom.
                const float scale = window->framebufferScale();
                const int px = int(s.click.x * scale), py = fb_h - 1 - int(s.click.y * scale);  // where it was pressed
                if (s.dirty) renderer.prepare(s.scene, presetDir(s));
                PickResult hit = renderer.pick(s.scene, FrameInput{fb_w, fb_h, window->time(), frame}, px, py);
                if (hit.light >= 0) {
                    s.selected_light = hit.light;
                } else if (hit.object >= 0) {
                    s.selected = hit.object;
                    s.selected_light = -1;
                    s.outline = true;
                    s.dirty = true;  // the Stats panel shows the selected object's counts, filled after prepare()
                } else {
                    s.outline = false;  // a click on the background hides the outline; the panels keep their object
                }
                s.textures_generation = ~0ull;
                ui_layer->invalidate();
                active_until = window->time() + 1.0;
            }
            // Esc while a model loads abandons the load (and closes the window otherwise).
            bool cancel_load = false;
            if (loading.active) {
                for (auto it = input.keys_pressed.begin(); it != input.keys_pressed.end();) {
                    if (it->key == GLFW_KEY_ESCAPE) {
                        cancel_load = true;
                        it = input.keys_pressed.erase(it);
                    } else {
                        ++it;
                    }
                }
            }
            handleKeys(s, input.keys_pressed, io.WantCaptureKeyboard, *window, screenshot_requested);
            if (s.lesson_step != 0) {
                // PgDn / PgUp: the next or previous preset of presets/lessons.txt (the first from elsewhere).
                if (auto i = nextLesson(s.lessons, s.preset_path, s.lesson_step)) {
                    loadInto(s, s.lessons[*i].preset, opt.overrides);
                    std::cerr << "lesson " << (*i + 1) << " of " << s.lessons.size() << ": " << s.lessons[*i].preset << "\n";
                }
                s.lesson_step = 0;
            }
            // Input keeps the loop drawing for a second: ImGui's hover, tooltips and text cursor need frames.
            if (!input.keys_pressed.empty() || input.scroll != 0.0 || dx || dy || io.WantTextInput ||
                window->mouseButtonDown(GLFW_MOUSE_BUTTON_LEFT) || window->mouseButtonDown(GLFW_MOUSE_BUTTON_RIGHT) ||
                window->mouseButtonDown(GLFW_MOUSE_BUTTON_MIDDLE) || fb_w != s.last_fb_w || fb_h != s.last_fb_h)
                active_until = window->time() + 1.0;
            s.last_fb_w = fb_w;
            s.last_fb_h = fb_h;

            if (refreshMipChain(s, renderer)) ui_layer->invalidate();
            ImGui_ImplOpenGL3_NewFrame();
            if (frame == 0) UiLayer::sampleFontNearest();  // the font texture exists from here
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            updateCompare(s);
            if (s.show_ui) drawUi(s, opt.overrides);
            if (s.show_shortcuts) drawShortcutsWindow(&s.show_shortcuts);
            if (s.right && fb_w > 0) {
                // The split's divider and labels, over the view (in screenshots of the window too, as --split draws them).
                const SplitLayout l = splitLayout(s.scene, fb_w, fb_h, FrameInput{fb_w, fb_h});
                std::vector<std::pair<std::string, std::string>> left_keys, right_keys;
                for (const auto& [k, v] : s.scene.compare.right) {
                    left_keys.emplace_back(k, presetValueLabel(s.scene, k, "?"));
                    right_keys.emplace_back(k, presetValueLabel(*s.right, k, "?"));
                }
                SplitDecorations d;
                d.width = float(fb_w) / s.fb_scale;
                d.height = float(fb_h) / s.fb_scale;
                d.divider = l.side_by_side ? -1.0f : float(l.split_x) / float(fb_w);
                d.left_label = splitLabel(left_keys);
                d.right_label = splitLabel(right_keys);
                drawSplitDecorations(ImGui::GetForegroundDrawList(), d);
            }
            if (loading.active) {
                LoadingView view{fs::path(loading.file).filename().string(), toString(loading.phase), loading.fraction,
                                 loading.seconds, loading.loads};
                cancel_load |= drawLoadingOverlay(view);
                ui_layer->invalidate();  // the bar moves every frame
            }
            if (cancel_load) {
                renderer.cancelLoads();
                // The objects keep the meshes they draw, and the scene says so again.
                for (size_t i = 0; i < s.scene.objects.size(); ++i)
                    if (auto drawn = renderer.drawnMesh(i); drawn && *drawn != s.scene.objects[i].mesh) {
                        s.scene.objects[i].mesh = *drawn;
                        s.dirty = true;
                    }
                std::cerr << "loading cancelled: " << loading.file << "\n";
            }
            // A background load finished (or failed): the next prepare() puts it to use.
            if (renderer.pollLoads()) s.dirty = true;

            if (s.reload_all) {
                renderer.reloadAll();
                s.reload_all = false;
                s.dirty = true;
                std::cerr << "reload: everything (F5)\n";
            }
            if (s.dirty) {
                PrepareReport report = renderer.prepare(s.scene, presetDir(s));
                s.problems.clear();
                for (const auto& e : report.asset_errors)
                    s.problems.push_back({describeKeyProblem(s.preset_locations, s.preset_path, e.key, e.message), {}});
                for (size_t i = 0; i < report.shader_errors.size(); ++i) {
                    const gl::Diagnostic& d = report.shader_errors[i];
                    // The offending line once per line, not under each of its messages.
                    bool same_line = i > 0 && report.shader_errors[i - 1].file == d.file &&
                                     report.shader_errors[i - 1].line == d.line;
                    s.problems.push_back({d.format(), same_line ? std::string() : d.source_line});
                }
                for (const auto& w : report.warnings) std::cerr << attributedWarning(w, s.preset_path) << "\n";
                // Say each new error once on the terminal too, for the editor beside the window.
                for (const auto& p : s.problems)
                    if (!reported.count(p.text)) std::cerr << p.text << "\n";
                reported.clear();
                for (const auto& p : s.problems) reported.insert(p.text);
                s.uniform_widgets.clear();
                for (const CustomUniform& u : renderer.customUniforms()) {
                    UniformWidget w;
                    w.name = u.name;
                    w.kind = u.type == GL_BOOL ? UniformWidget::Bool : u.type == GL_INT ? UniformWidget::Int : UniformWidget::Float;
                    w.components = u.components;
                    w.min = u.min;
                    w.max = u.max;
                    w.defaults = u.defaults;
                    w.color = u.color;
                    s.uniform_widgets.push_back(w);
                }
                if (timing.pending) timing.built = FileWatcher::Clock::now();
                if (watcher) {
                    std::set<std::string> files = renderer.watchedFiles();
                    files.insert(s.preset_path);
                    watcher->setFiles(files);
                }
                // Only when a texture was (re)loaded: a camera drag re-prepares every frame.
                if (fillTexturesView(s, renderer)) ui_layer->invalidate();  // a new texture may reuse a GL name
                const SceneObject* selected = selectedObject(s);
                RenderStats rs = renderer.stats(size_t(std::max(s.selected, 0)));
                s.live.object = selected ? objectLabel(*selected, size_t(s.selected)) : "no object";
                s.live.instances = selected ? selected->instances.total() : 0;
                s.live.objects = s.scene.objects.size();
                s.live.triangles = rs.triangles;
                s.live.vertices = rs.vertices;
                s.live.program = rs.program;
                s.live.mesh_rows = inspectorRows(renderer.meshInfo(size_t(std::max(s.selected, 0))).get());
                s.dirty = false;
            }
            std::string want_title = "Shader Playground - " + (s.scene.title.empty() ? first : s.scene.title);
            if (want_title != title) window->setTitle(title = want_title);

            // The 3D frame. Without MSAA the renderer draws straight into the
            // window: a blit from an offscreen target costs llvmpipe about 4 ms
            // at 1280x720 (docs/performance.md). With MSAA it draws into the
            // same multisampled OffscreenTarget as headless mode and resolves.
            if (fb_w > 0 && fb_h > 0) {
                const bool msaa = s.scene.output.msaa >= 2;
                if (!msaa) target.reset();
                else if (!target || target->width() != fb_w || target->height() != fb_h)
                    target = std::make_unique<OffscreenTarget>(fb_w, fb_h, s.scene.output.msaa);
                const double now = window->time();
                if (target) target->bind();
                else glBindFramebuffer(GL_FRAMEBUFFER, 0);
                FrameInput input_frame{fb_w, fb_h, now, frame};
                // The selection is outlined only while the UI is shown: a screenshot is the scene alone.
                input_frame.selected_object = s.show_ui && s.outline && opt.screenshot.empty() ? s.selected : -1;
                updateCompare(s);
                if (!s.right) {
                    renderer.draw(s.scene, input_frame);
                } else {
                    // The split view: each side drawn by its own scene, scissored (the renderer is prepared
                    // for one scene at a time; meshes and textures the two share stay loaded).
                    const SplitLayout l = splitLayout(s.scene, fb_w, fb_h, input_frame);
                    glEnable(GL_SCISSOR_TEST);
                    renderer.prepare(s.scene, presetDir(s));
                    glScissor(0, 0, l.split_x, fb_h);
                    renderer.draw(s.scene, l.left);
                    renderer.prepare(*s.right, presetDir(s));
                    glScissor(l.split_x, 0, fb_w - l.split_x, fb_h);
                    FrameInput right_frame = l.right;
                    right_frame.selected_object = -1;
                    renderer.draw(*s.right, right_frame);
                    glDisable(GL_SCISSOR_TEST);
                }
                s.live.draw_calls = renderer.drawCalls();
                if (target) target->present(0);
                if (!s.right) {
                    if (s.inspector.update(renderer, s.scene, input_frame)) ui_layer->invalidate();
                } else if (auto pin = s.inspector.pinned()) {
                    // A probe on the right-hand side inspects the right-hand scene (the renderer is prepared for it).
                    const SplitLayout l = splitLayout(s.scene, fb_w, fb_h, input_frame);
                    const bool right_side = pin->first >= l.split_x;
                    if (!right_side) renderer.prepare(s.scene, presetDir(s));
                    if (s.inspector.update(renderer, right_side ? *s.right : s.scene, right_side ? l.right : l.left))
                        ui_layer->invalidate();
                    if (!right_side) renderer.prepare(*s.right, presetDir(s));
                }
                // The 3D frame without the UI, for screenshots.
                auto pixels = [&] {
                    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
                    glReadBuffer(GL_BACK);
                    return readBoundRgb(fb_w, fb_h);
                };

                // --frames counts the frames of the scene as loaded, not those drawn while a model loads.
                if (!renderer.loading().active) ++settled_frames;
                const bool last = opt.frames > 0 && settled_frames >= uint64_t(opt.frames);
                if (screenshot_requested) {
                    std::string name = timestampedName();
                    try {
                        writePng(name, fb_w, fb_h, pixels());
                        s.presets.message = "screenshot " + name;
                        s.presets.message_is_error = false;
                    } catch (const std::exception& e) {
                        s.presets.message = e.what();
                        s.presets.message_is_error = true;
                    }
                    screenshot_requested = false;
                }
                if (!opt.screenshot.empty() && (last || window->shouldClose())) {
                    try {
                        writePng(opt.screenshot, fb_w, fb_h, pixels());
                    } catch (const std::exception& e) {
                        std::cerr << "playground: " << e.what() << "\n";
                        exit_code = kExitBadInput;
                    }
                }
                if (last) window->requestClose();
                // The magnifier, after the screenshots (they are the 3D frame alone), before the panels.
                if (s.scene.debug.magnify >= 2) {
                    const float scale = window->framebufferScale();
                    magnifier.draw(fb_w, fb_h, int(cx * scale), fb_h - 1 - int(cy * scale), s.scene.debug.magnify);
                    active_until = window->time() + 1.0;  // it follows the cursor
                }
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                glViewport(0, 0, fb_w, fb_h);
                // A frame after a sleep says how long the sleep was, not what a frame costs.
                if (frame > 0 && !waited) s.live.frame_ms.push_back(float((now - last_time) * 1000.0));
                // The frame times while a model loads, said when it is done (the issue's bound: 50 ms).
                const bool still_loading = renderer.loading().active;  // not the frame that shows the new mesh
                if (loading.active && still_loading && frame > 0 && !waited)
                {
                    load_frame_ms.push_back((now - last_time) * 1000.0);
                    if (load_frame_ms.back() > slowest_load_frame) {
                        slowest_load_frame = load_frame_ms.back();
                        slowest_load_phase = toString(loading.phase);
                    }
                }
                if (!loading.active && was_loading && !load_frame_ms.empty()) {
                    std::sort(load_frame_ms.begin(), load_frame_ms.end());
                    std::fprintf(stderr, "load finished: %zu frames drawn during it, median %.1f ms, max %.1f ms (%s)\n",
                                 load_frame_ms.size(), load_frame_ms[load_frame_ms.size() / 2], load_frame_ms.back(),
                                 slowest_load_phase.c_str());
                    load_frame_ms.clear();
                    slowest_load_frame = 0.0;
                }
                was_loading = loading.active;
                last_time = now;
                while (s.live.frame_ms.size() > 300) s.live.frame_ms.pop_front();
                // A display a person can read, and one that lets the UI layer
                // keep its cache between updates.
                if (now - s.stats_shown_at >= 0.25 || s.live.program != s.stats.program) {
                    s.stats = s.live;
                    s.stats_shown_at = now;
                }
            }
            ImGui::Render();
            ui_layer->draw(ImGui::GetDrawData(), fb_w, fb_h);
            window->swapBuffers();
            if (opt.log_frame_times) {
                const auto t = FileWatcher::Clock::now();
                if (frame >= 10) swap_intervals.push_back(std::chrono::duration<double, std::milli>(t - last_swap).count());
                last_swap = t;
            }
            if (timing.pending) {
                // glFinish would change what is measured; the swap has waited for the frame.
                auto ns = [](FileWatcher::Clock::time_point t) {
                    return (long long)std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
                };
                if (opt.log_reload_timing)
                    std::cerr << "reload-timing: event_ns=" << ns(timing.event) << " taken_ns=" << ns(timing.taken)
                              << " built_ns=" << ns(timing.built) << " presented_ns=" << ns(FileWatcher::Clock::now())
                              << std::endl;
                timing.pending = false;
            }
        }
        if (opt.log_frame_times && !swap_intervals.empty()) {
            std::sort(swap_intervals.begin(), swap_intervals.end());
            std::cout << "frame-time-median-ms: " << swap_intervals[swap_intervals.size() / 2] << " over "
                      << swap_intervals.size() << " frames" << std::endl;
        }
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return exit_code;
}

}  // namespace sp
