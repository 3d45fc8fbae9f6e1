// STL, read by the playground itself like OBJ and PLY (io/obj_reader.h, io/ply_reader.h): binary
// (80-byte header, a count, 50 bytes a triangle) or ASCII (solid / facet normal / vertex), in one pass
// of 1 MiB chunks. STL shares no vertices: each triangle is three, with its facet's normal (the
// triangle's own when the file's is zero or not finite), as assimp gives them; `mesh.weld` joins
// them. A binary file is one whose size is 84 + 50 x its count, whatever its header says; a count
// the file cannot hold is refused before anything is allocated.
#pragma once

#include <string>

#include "io/model_loader.h"

namespace sp {

LoadedModel readStlFile(const std::string& path, const ImportProgress& progress = {});
LoadedModel readStlBytes(const std::string& bytes, const std::string& path);
bool isStlFile(const std::string& path);  // by its extension

}  // namespace sp
