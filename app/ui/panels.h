// Dear ImGui panels. Each edits one part of the scene state and returns
// whether it changed it; none makes a GL call or owns state of its own
// beyond what it is given. The window front end applies the changes.
#pragma once

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace sp {

// Lighting: what C = sum_i (ambient + diffuse + specular) is made of.
bool drawMaterialPanel(MaterialSettings& material);
// `selected`: the light to show open and highlighted (-1 none); a click on one selects it.
bool drawLightsPanel(std::vector<Light>& lights, int& selected);
bool drawFogPanel(FogSettings& fog);

// The Objects panel: the scene's objects in draw order; select, add a
// built-in or a file, duplicate, delete, rename, show/hide. `selected` is
// the object the Mesh, Transform, Material and Textures panels edit.
bool drawObjectsPanel(std::vector<SceneObject>& objects, int& selected, const std::vector<std::string>& mesh_files);
// The selected object's own keys: name, instances, and its overrides of
// [shading] and [depth] (a checkbox per key: set here, or as the scene says).
bool drawObjectPanel(Scene& scene, SceneObject& object, size_t index);

// Geometry and view.
bool drawScenePanel(MeshSettings& mesh, TransformSettings& transform, const std::vector<std::string>& mesh_files);
// `selected_distance`: the selected object's eye distance, for the depth-step readout (0: none).
bool drawCameraPanel(CameraSettings& camera, float selected_distance = 0.0f);
bool drawShadingPanel(ShadingSettings& shading, DebugSettings& debug, DepthSettings& depth);
bool drawBackgroundPanel(BackgroundSettings& background, OutputSettings& output);

// Textures, normal mapping, sky and environment: the [texture], [normal_map],
// [skybox] and [environment] keys. The front end fills the view with what
// the renderer loaded (GL texture names for the previews, sizes, levels).
struct TextureSlotView {
    unsigned texture = 0;  // GL name of the loaded texture, 0 = none
    int width = 0, height = 0, levels = 0;
    std::string error;     // why the magenta-black stand-in is shown
};
struct MipLevelView {
    unsigned texture = 0;  // a copy of one level, for display
    int width = 0, height = 0;
};
struct TexturesView {
    TextureSlotView slots[4];            // diffuse, normal, height, specular
    int preview_slot = 0;                // which slot's mip chain to show (edited by the panel)
    std::vector<MipLevelView> mip_chain; // of preview_slot, level 0 first
    float max_anisotropy = 1.0f;         // GL_MAX_TEXTURE_MAX_ANISOTROPY
    std::vector<std::string> image_files;   // under assets/
    std::vector<std::string> skybox_dirs;   // folders under assets/ with cube faces
};
bool drawTexturesPanel(Scene& scene, SceneObject& object, TexturesView& view);
bool drawParallaxPanel(ParallaxSettings& parallax);
bool drawSkyPanel(SkyboxSettings& skybox, EnvironmentSettings& environment, const TexturesView& view);

// Camera shortcuts of the Textures panel: a plane receding to the horizon
// (minification) and a quad seen up close (magnification).
void setupRecedingPlane(Scene& scene, SceneObject& object);
void setupMagnifiedQuad(Scene& scene, SceneObject& object);

// The preset's title, description and "look at" line for the learner; `lesson`: "Lesson 3 of 40:
// Shading models" when the preset is one of the lessons (PgDn / PgUp), else "".
void drawInfoPanel(const Scene& scene, const std::string& lesson = "");

// What the Stats panel shows; filled by the front end.
struct StatsView {
    std::deque<float> frame_ms;  // the last few seconds of frame times
    std::string object;          // the selected object's label
    size_t triangles = 0, vertices = 0;  // of its mesh (one copy)
    int instances = 1;
    size_t objects = 0;          // in the scene
    int draw_calls = 0;          // of the last frame
    std::string renderer;        // GL_RENDERER and version
    std::string program;         // the shader variant in use
    // The mesh inspector (render/renderer.h MeshInfo): label, value rows of the selected object's mesh.
    std::vector<std::pair<std::string, std::string>> mesh_rows;
};
void drawStatsPanel(const StatsView& stats);

// A model loading in the background: its file, phase and share done (-1: unknown), shown over the
// view with a progress bar and a Cancel button; returns whether Cancel was pressed.
struct LoadingView {
    std::string file;
    std::string phase;
    float fraction = -1.0f;
    double seconds = 0.0;
    int loads = 1;
};
bool drawLoadingOverlay(const LoadingView& view);

// The Presets panel: it lists, the front end loads and saves.
struct PresetsView {
    std::vector<std::string> files;  // presets/*.toml and the opened preset's folder
    std::string current;             // the preset opened, "" if none
    std::string message;             // the last load or save result
    bool message_is_error = false;
    std::string save_as_name;        // edited by the panel
};
struct PresetAction {
    enum Kind { None, Load, Save, SaveAs, ReloadAll } kind = None;
    std::string path;  // for Load and SaveAs
};
PresetAction drawPresetsPanel(PresetsView& view);

// Problems of the current scene (shader, asset), shown until fixed: each a
// `file:line: message` and, when known, the offending source line.
struct Problem {
    std::string text;
    std::string source_line;
};
// Returns true when "Reload all (F5)" was pressed.
bool drawProblemsPanel(const std::vector<Problem>& problems);

// A custom shader's own uniform, as the UI shows it (from GL introspection
// and the `// ui: MIN MAX DEFAULT` annotation).
struct UniformWidget {
    std::string name;
    enum Kind { Float, Int, Bool } kind = Float;
    int components = 1;
    float min = 0.0f, max = 1.0f;
    std::vector<float> defaults;
    bool color = false;
};
// F1: every shortcut of the window, in one table.
void drawShortcutsWindow(bool* open);

bool drawCustomUniformsPanel(const std::vector<UniformWidget>& widgets, std::map<std::string, UniformValue>& values);

}  // namespace sp
