// Copies of each mip level of a texture as textures of their own, so that a
// UI can show the chain side by side (a GL 3.3 context has no texture views).
#pragma once

#include <vector>

#include "gl/gl_objects.h"
#include "render/texture_set.h"

namespace sp {

struct MipLevelCopy {
    gl::Texture texture;
    int width = 0, height = 0;
};

// Reads every level of `source` back (glGetTexImage) and uploads it alone,
// sampled nearest so each texel shows.
std::vector<MipLevelCopy> copyMipLevels(const GpuTexture& source);

}  // namespace sp
