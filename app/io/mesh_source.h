// From the preset's [mesh] to a MeshData: a built-in by name, or a model file
// looked up relative to the preset's directory, then to assets/.
#pragma once

#include <string>
#include <vector>

#include "geometry/mesh_data.h"
#include "io/model_loader.h"
#include "scene/scene.h"

namespace sp {

// The file a mesh source names, or "" when none exists (or it is a built-in).
std::string resolveMeshPath(const std::string& source, const std::string& preset_dir,
                            const std::string& assets_dir);

// Throws AssetError (io/model_loader.h) naming the file and what is wrong;
// LoadCancelled when `progress->cancel` is set (checked between the phases).
// With `tangents`, fills Vertex::tangent (geometry/tangent_space.h); without,
// it keeps its default, which nothing reads then.
// The mesh with its parts, materials and embedded images when the file has
// materials and `settings.materials` is "file"; else one part, no materials.
LoadedModel loadSceneMesh(const MeshSettings& settings, const std::string& preset_dir,
                       const std::string& assets_dir, std::vector<std::string>& warnings, bool tangents = true,
                       const ModelImportLimits& limits = {}, LoadProgress* progress = nullptr);

}  // namespace sp
