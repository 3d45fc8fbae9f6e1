// What the panels show of what the renderer loaded: the Textures panel's slots and mip chain, the
// Stats panel's mesh rows, the skybox folders to choose from. Filled only when the renderer's data changed.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "render/renderer.h"
#include "window/window_state.h"

namespace sp {

// The folders under assets/ (one level down from any folder) holding cube map faces.
std::vector<std::string> skyboxFolders(const std::string& assets);

// Fills the Textures panel's view when the renderer's textures changed; returns whether they did.
bool fillTexturesView(WindowState& s, const Renderer& renderer);

// Copies the preview slot's mip levels when it shows another texture than last time.
// Returns whether it did (the UI layer must then re-render: new textures may reuse old names).
bool refreshMipChain(WindowState& s, const Renderer& renderer);

// The Stats panel's mesh inspector rows, from what the renderer measured when it loaded the mesh.
std::vector<std::pair<std::string, std::string>> meshRows(const MeshInfo* m);

}  // namespace sp
