#include "render/texture_previews.h"

#include <algorithm>
#include <string>

namespace sp {

std::vector<MipLevelCopy> copyMipLevels(const GpuTexture& source) {
    std::vector<MipLevelCopy> out;
    if (!source.texture) return out;
    std::vector<uint8_t> pixels;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int level = 0; level < source.levels; ++level) {
        MipLevelCopy copy;
        copy.width = std::max(source.width >> level, 1);
        copy.height = std::max(source.height >> level, 1);
        pixels.resize(size_t(copy.width) * size_t(copy.height) * 4);
        glBindTexture(GL_TEXTURE_2D, source.texture.id());
        // Float textures (HDR) come back clamped to [0,1] as bytes: enough to look at.
        glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        copy.texture = gl::makeTexture2D("mip level " + std::to_string(level) + " preview");
        glBindTexture(GL_TEXTURE_2D, copy.texture.id());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, copy.width, copy.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        out.push_back(std::move(copy));
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    return out;
}

}  // namespace sp
