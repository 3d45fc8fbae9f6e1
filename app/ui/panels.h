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
bool drawLightsPanel(std::vector<Light>& lights);
bool drawFogPanel(FogSettings& fog);

// Geometry and view.
bool drawScenePanel(MeshSettings& mesh, TransformSettings& transform, const std::vector<std::string>& mesh_files);
bool drawCameraPanel(CameraSettings& camera);
bool drawShadingPanel(ShadingSettings& shading, DebugSettings& debug);
bool drawBackgroundPanel(BackgroundSettings& background, OutputSettings& output);

// The preset's title and description for the learner.
void drawInfoPanel(const Scene& scene);

// What the Stats panel shows; filled by the front end.
struct StatsView {
    std::deque<float> frame_ms;  // the last few seconds of frame times
    size_t triangles = 0, vertices = 0;
    std::string renderer;        // GL_RENDERER and version
    std::string program;         // the shader variant in use
};
void drawStatsPanel(const StatsView& stats);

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
bool drawCustomUniformsPanel(const std::vector<UniformWidget>& widgets, std::map<std::string, UniformValue>& values);

}  // namespace sp
