#include "window/key_commands.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "window/preset_session.h"

namespace sp {

void handleKeys(WindowState& s, const std::vector<KeyPress>& keys, bool imgui_wants_keyboard, bool& screenshot_requested) {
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
            case GLFW_KEY_V: s.vertex.toggleArmed(); continue;
            case GLFW_KEY_G: {
                DebugSettings& d = s.scene.debug;
                const bool on = !(d.axes || d.light_lines);
                d.axes = d.light_lines = on;
                break;
            }
            case GLFW_KEY_O: s.scene.debug.observer = !s.scene.debug.observer; break;
            case GLFW_KEY_M: s.show_matrices = !s.show_matrices; continue;
            case GLFW_KEY_C: s.compare_on = !s.compare_on; continue;
            case GLFW_KEY_Z: s.scene.debug.magnify = s.scene.debug.magnify ? 0 : 4; break;
            case GLFW_KEY_PAGE_DOWN: s.lesson_step = 1; continue;
            case GLFW_KEY_F1: s.show_shortcuts = !s.show_shortcuts; continue;
            case GLFW_KEY_E: s.open_editor = true; continue;
            case GLFW_KEY_PAGE_UP: s.lesson_step = -1; continue;
            case GLFW_KEY_F12: screenshot_requested = true; continue;
            case GLFW_KEY_F5: s.reload_all = true; continue;
            case GLFW_KEY_ESCAPE: s.close_requested = true; continue;  // the window asks first when changes are unsaved
            case GLFW_KEY_D: s.docked = !s.docked; continue;
            case GLFW_KEY_SPACE: s.playback.playing = !s.playback.playing; continue;
            case GLFW_KEY_COMMA: s.playback.step(s.scene.animation, -1); continue;
            case GLFW_KEY_PERIOD: s.playback.step(s.scene.animation, +1); continue;
            default: continue;
        }
        s.dirty = true;
    }
}

}  // namespace sp
