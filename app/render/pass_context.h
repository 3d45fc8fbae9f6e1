// What a pass drawn beside the frame (the debug overlays, picking) reads of the renderer: its programs
// and the mesh each object draws now. The renderer makes one per frame; the passes own nothing of it.
#pragma once

#include <cstddef>
#include <functional>

#include "render/gpu_mesh.h"
#include "render/program_cache.h"

namespace sp {

struct PassContext {
    ProgramCache& programs;
    std::function<const GpuMesh*(size_t object)> mesh;  // null: the object has no mesh loaded yet
};

}  // namespace sp
