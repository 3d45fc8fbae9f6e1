// What the window keeps between frames: the scene it edits (the truth the renderer reads) and each
// window feature's own state. The features (one file each) take it by reference.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/lesson_list.h"
#include "render/texture_previews.h"
#include "scene/preset.h"
#include "scene/scene.h"
#include "ui/panels.h"
#include "window/inspector_tool.h"
#include "window/shader_editor.h"
#include "window/playback.h"
#include "window/vertex_tool.h"

namespace sp {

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
    VertexTool vertex;                         // V, then a click: the vertex tracer (vertex_tool.h)
    bool show_matrices = false;                // M: the Matrices panel of the selected object
    ShaderEditor editor;                       // E: the selected object's shaders on screen (shader_editor.h)
    bool open_editor = false;                  // E or its button this frame: open it on the selected object
    std::vector<gl::Diagnostic> shader_errors; // the last prepare()'s, for the editor's marks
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
    bool close_requested = false;              // Esc: close, after the unsaved-changes prompt if it must ask
    float ui_scale = 1.0f;                     // the View section's setting; the frame loop applies a change
    bool docked = false;                       // D: the panels in columns beside the view, which shrinks
    Playback playback;                         // [animation]: Space, `,` `.`, the timeline (playback.h)
    // What the view shows (updateShownScenes, split_view.h): the scene and the split's right side at the
    // playback's time, each camera framed for its part of the view (framedCamera, geometry/transforms.h).
    Scene shown;
    std::optional<Scene> shown_right;
    bool shown_ready = false;
    // The 3D view in framebuffer pixels (origin bottom-left): the whole frame, or what the docked columns leave.
    int view_x = 0, view_w = 0;
    struct {
        bool inspector = false, matrices = false, vertex = false;  // their docked tabs were shown last frame
    } tab_shown;
    struct {
        bool down = false;                     // the left button was pressed over the view, not a panel
        double x = 0, y = 0;                   // where it was pressed (window coordinates)
    } click;
};

// The scene the view shows (`shown`), once a frame has been drawn; the scene itself before.
inline const Scene& viewScene(const WindowState& s) { return s.shown_ready ? s.shown : s.scene; }

// The selected object, or null when the scene has none.
SceneObject* selectedObject(WindowState& s);

// The folder of the loaded preset ("" when none): relative asset paths are read from there.
std::string presetDir(const WindowState& s);

}  // namespace sp
