// Stanford PLY, read by the playground itself like OBJ (io/obj_reader.h): one pass over the file in
// 1 MiB chunks, straight into the mesh, nothing held per face. assimp built a scene of its own and
// then our mesh from it: a 3M-triangle binary PLY took 5.2 s and 1.12 GB (docs/performance.md).
//
// Read: the three formats (ascii, binary_little_endian, binary_big_endian) and every property type;
// of `vertex`: x y z, nx ny nz, s t (or u v, texture_u texture_v, texture_s texture_t), red green
// blue (uchar /255 or float); of `face`: vertex_indices (or vertex_index), a polygon fanned into
// triangles from its first corner. Other elements and properties are skipped. A face with an index
// out of range or on a non-finite vertex is skipped and counted in a warning; a file without faces is
// drawn as its points. Counts in the header are checked against the file's size before anything is
// allocated for them.
#pragma once

#include <string>

#include "io/model_loader.h"

namespace sp {

// Throws AssetError naming the file. `progress` hears the share of the file read.
LoadedModel readPlyFile(const std::string& path, const ImportProgress& progress = {});
// The same for a file's bytes (the fuzzer, a UTF-16 conversion); `path` names it.
LoadedModel readPlyBytes(const std::string& bytes, const std::string& path);

bool isPlyFile(const std::string& path);  // by its extension

}  // namespace sp
