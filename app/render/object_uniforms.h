// The uniforms of one object's draw: every row of the uniform table (render/uniform_table.h) the
// program uses, then a custom program's own uniforms. One function for every pass that draws an object
// (the frame, the overlays, picking, the probe, the watchdog's trial), so they all see the same values.
#pragma once

#include "render/frame_input.h"
#include "render/program_cache.h"
#include "scene/file_material.h"
#include "scene/scene.h"

namespace sp {

// `surface`: a part's material and textures (a model drawn with its file's materials) instead of the object's.
void setObjectUniforms(const CachedProgram& program, const Scene& scene, const SceneObject& object,
                       const FrameInput& frame, const Surface* surface = nullptr);

}  // namespace sp
