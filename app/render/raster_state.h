// The GL raster state of one object's draw: z-buffer test and writes, face
// culling, polygon mode. The frame, the picking buffer and the pixel
// inspector's probe set it the same way, so that each sees what the frame drew.
#pragma once

#include <epoxy/gl.h>

#include "scene/scene.h"

namespace sp {

// The z-buffer and face culling as the object's (effective) settings say.
void applyRasterState(const ShadingSettings& shading, const DepthSettings& depth);
// The defaults the rest of a frame (the UI, markers) expects: fill, depth test LESS with writes.
void restoreRasterState();

}  // namespace sp
