// Bringing the renderer up to date with the scene (Renderer::prepare) and what the panels learn from it:
// the Problems list (each new one also said once on the terminal), the custom program's uniform widgets,
// the selected object's counts and mesh rows.
#pragma once

#include <set>
#include <string>

#include "render/renderer.h"
#include "window/window_state.h"

namespace sp {

class SceneSync {
public:
    // Prepares the renderer for s.scene and fills what the panels show of it; clears s.dirty.
    // Returns whether the Textures view changed (the UI layer must then draw again).
    bool prepare(WindowState& s, Renderer& renderer);

private:
    std::set<std::string> reported_;  // problems already printed
};

}  // namespace sp
