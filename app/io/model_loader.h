// Model files through assimp: triangulated, node transforms applied, every
// mesh of the file merged into one MeshData. Faces that are lines or points
// are kept apart so that a file of only those still draws something.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/mesh_data.h"
#include "io/asset_error.h"

namespace sp {

struct LoadedModel {
    MeshData mesh;
    std::vector<std::string> warnings;  // what was skipped or repaired, for the user
};

// Throws AssetError when the file cannot be read or holds nothing drawable.
LoadedModel loadModelFile(const std::string& path);

}  // namespace sp
