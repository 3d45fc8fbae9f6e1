// `--mesh-info`: the mesh inspector's figures as JSON on stdout (one object
// per scene object; with one object, its fields are at the top level too).
#pragma once

#include <string>
#include <vector>

#include "render/renderer.h"

namespace sp {

struct MeshInfoEntry {
    std::string object;  // its label: the name, or objects.N
    MeshInfo info;
};

std::string meshInfoJson(const std::vector<MeshInfoEntry>& entries);

}  // namespace sp
