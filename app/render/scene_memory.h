// The scene memory budget (--scene-memory-limit, default 1 GiB): what one scene's textures and meshes
// may take on the GPU, which on llvmpipe is this process's own memory. Each prepare() counts every
// distinct texture and mesh the scene asks for, in the order of its objects, before it is built:
// a texture by its file's header (width x height x texel size, x 4/3 with mipmaps), a built-in mesh
// by its resolution, a model file by what its import gave. One that would take the scene past the
// budget is not built; its key reports the budget, and the objects before it draw as usual.
#pragma once

#include <cstddef>
#include <set>
#include <string>

namespace sp {

inline constexpr size_t kDefaultSceneMemoryBytes = size_t(1) << 30;

class SceneMemory {
public:
    explicit SceneMemory(size_t limit = kDefaultSceneMemoryBytes) : limit_(limit) {}
    void setLimit(size_t limit) { limit_ = limit; }
    size_t limit() const { return limit_; }

    // A prepare starts: nothing is counted.
    void begin();
    // Counts `bytes` for `key` (a texture or mesh cache key: counted once however many objects share
    // it). Returns "" when it fits, else the refusal, naming the budget; a refused key is not counted.
    std::string charge(const std::string& key, size_t bytes);
    size_t used() const { return used_; }

private:
    size_t limit_;
    size_t used_ = 0;
    std::set<std::string> counted_;
};

// "341.3 MiB": sizes in messages.
std::string describeBytes(size_t bytes);

// Bytes of a texture of w x h texels of `texel_bytes` each, with its mip chain when `mipmaps`.
size_t textureBytes(long long width, long long height, size_t texel_bytes, bool mipmaps);

}  // namespace sp
