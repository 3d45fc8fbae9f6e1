// Wavefront OBJ and its MTL materials, read by the playground itself: the
// fastest path from the file to a mesh (docs/performance.md, "Model
// loading"): one pass over the text in 1 MiB chunks, numbers by
// std::from_chars, each distinct v/vt/vn corner one vertex (an open-addressing
// table), faces grouped by `usemtl`, nothing stored per corner. assimp reads
// every other format (io/model_loader.cpp).
//
// Read: v (x y z, and r g b vertex colours when given), vt, vn, f (any
// polygon: triangles as they are, larger ones ear-clipped in their plane so
// that concave ones stay inside their outline; negative indices count back),
// l (line strips), p (points), usemtl, mtllib; `\` continues a line. Every
// other statement (o, g, s, curves) is skipped. A face whose index is 0, out of
// range, or names a non-finite vertex is skipped and counted in a warning.
//
// MTL: newmtl, Kd, Ka, Ks, Ns, map_Kd, map_Ks, map_Bump / bump / norm
// (options such as -bm 0.5 before the file name are skipped), into
// FileMaterial as scene/file_material.h says.
#pragma once

#include <string>

#include "io/model_loader.h"

namespace sp {

// Throws AssetError naming the file. `bytes`: the text, when not read from `path` (UTF-16 converted, the
// fuzzer); an MTL file is still looked up beside `path`.
// `progress` hears the share of the file's bytes read (phase read), then the import phase.
LoadedModel readObjFile(const std::string& path, const ImportProgress& progress = {});
LoadedModel readObjText(const std::string& bytes, const std::string& path);

}  // namespace sp
