#include "render/scene_memory.h"

#include <algorithm>
#include <cstdio>

namespace sp {

void SceneMemory::begin() {
    used_ = 0;
    counted_.clear();
}

std::string SceneMemory::charge(const std::string& key, size_t bytes) {
    if (counted_.count(key)) return {};
    const std::string budget = "the scene memory budget of " + describeBytes(limit_) + " (--scene-memory-limit SIZE raises it)";
    if (bytes > limit_) return "needs " + describeBytes(bytes) + ", more than all of " + budget;
    if (used_ > limit_ - bytes)
        return "needs " + describeBytes(bytes) + ", and the scene's textures and meshes before it take " +
               describeBytes(used_) + " of " + budget;
    counted_.insert(key);
    used_ += bytes;
    return {};
}

std::string describeBytes(size_t bytes) {
    char text[48];
    if (bytes >= (size_t(1) << 30) && bytes % (size_t(1) << 30) == 0)
        std::snprintf(text, sizeof text, "%zu GiB", bytes >> 30);
    else if (bytes >= (size_t(1) << 20))
        std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1 << 20));
    else
        std::snprintf(text, sizeof text, "%.1f KiB", double(bytes) / 1024.0);
    return text;
}

size_t textureBytes(long long width, long long height, size_t texel_bytes, bool mipmaps) {
    size_t total = 0;
    for (long long w = std::max(width, 1ll), h = std::max(height, 1ll);; w = std::max(w / 2, 1ll), h = std::max(h / 2, 1ll)) {
        total += size_t(w) * size_t(h) * texel_bytes;
        if (!mipmaps || (w == 1 && h == 1)) break;
    }
    return total;
}

}  // namespace sp
