// The scene's 2D textures on the GPU and the one sampler state they share.
//
// prepare() reconciles the four slots of [texture] (diffuse, normal, height,
// specular) with the scene: a slot is (re)loaded only when its source or the
// `mipmaps` flag changes, or its file changed on disk. A slot that fails to
// load shows the magenta-black "missing" checker and keeps reporting why.
// The sampler (filters, LOD, anisotropy, wrap, border) is a GL sampler
// object set from the scene on every bind, so editing those keys costs no
// reload.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "gl/gl_objects.h"
#include "io/asset_error.h"
#include "io/model_loader.h"
#include "render/scene_memory.h"
#include "scene/scene.h"
#include "texture/procedural_textures.h"

namespace sp {

// Texture units, as the shaders' sampler uniforms are set (docs/custom_shaders.md).
enum TextureUnit : GLint {
    kUnitDiffuse = 0,
    kUnitNormal = 1,
    kUnitHeight = 2,
    kUnitSpecular = 3,
    kUnitEnvironment = 4,
    kUnitMipLevels = 5,
};

struct GpuTexture {
    gl::Texture texture;
    int width = 0, height = 0;
    int levels = 1;            // mip levels that exist
    size_t bytes = 0;          // its levels' texels (render/scene_memory.h)
    std::string watch;         // the file to watch: the one read, or where a missing file would be
    std::string error;         // why the stand-in is shown
};

// The textures of every object, by what they were made from: objects naming
// the same file (or built-in) with the same `mipmaps` share one GPU texture.
class TextureCache {
public:
    // The texture for `key` (source | resolved path | mipmaps), made by `make` when absent.
    // The texture for `key` when it is loaded; null otherwise.
    std::shared_ptr<const GpuTexture> find(const std::string& key) const {
        auto it = entries_.find(key);
        return it == entries_.end() ? nullptr : it->second;
    }
    template <class Make>
    std::shared_ptr<const GpuTexture> get(const std::string& key, Make&& make) {
        auto& slot = entries_[key];
        if (!slot) {
            slot = std::make_shared<GpuTexture>(make());
            ++generation_;
        }
        return slot;
    }
    // Forgets the textures read from `files` (live reload); the next get() reloads them.
    // Returns whether any was.
    bool forget(const std::set<std::string>& files);
    void forgetAll() { entries_.clear(); }
    // Drops textures no object uses any more.
    void prune();
    uint64_t generation() const { return generation_; }
    size_t size() const { return entries_.size(); }

private:
    std::map<std::string, std::shared_ptr<GpuTexture>> entries_;
    uint64_t generation_ = 0;
};

// A model file's embedded images, which its materials name "*N".
struct EmbeddedTextures {
    std::string owner;  // the model file
    const std::vector<EmbeddedImage>* images = nullptr;
};

// One object's texture slots and its sampler state.
class TextureSet {
public:
    static constexpr int kSlots = 4;  // TextureRole order: diffuse, normal, height, specular

    TextureSet();

    // Loads what changed; appends load errors (by `key_prefix` + texture.* key) and warnings.
    void prepare(const TextureSettings& ts, DebugView view, const std::string& preset_dir, const std::string& assets_dir,
                 const std::string& key_prefix, TextureCache& cache, SceneMemory& memory,
                 std::vector<AssetProblem>& errors, std::vector<std::string>& warnings,
                 const EmbeddedTextures* embedded = nullptr);

    // Binds the slots in use and the "mip_levels" texture to their units,
    // with the sampler state of scene.texture; unbind() restores units 0..5.
    void bind(const TextureSettings& settings) const;
    void unbind() const;

    // The texture of a slot; null when the slot is "" (none).
    const GpuTexture* slot(TextureRole role) const;
    // Counts slot changes: a UI showing them compares it to know when to
    // copy previews again (a new texture may reuse an old GL name).
    uint64_t generation() const { return generation_; }
    // The driver's GL_MAX_TEXTURE_MAX_ANISOTROPY, 1 when unsupported.
    float maxAnisotropy() const { return max_anisotropy_; }

    // Live reload: the files the slots read (TextureCache::forget reloads them).
    std::set<std::string> files() const;

private:
    void prepareMipLevels(bool mipmaps);
    struct Slot {
        std::string key;  // source | resolved path | mipmaps; empty = not loaded
        std::shared_ptr<const GpuTexture> gpu;
    };
    std::array<Slot, kSlots> slots_;
    GpuTexture mip_levels_;  // one colour per level, the size of the diffuse texture
    std::string mip_levels_key_;
    gl::Sampler sampler_;
    float max_anisotropy_ = 1.0f;
    uint64_t generation_ = 0;
};

// 1 + floor(log2(max(w, h))): the levels of a full mip chain.
int mipLevelCount(int width, int height);

// glTexImage2D of `img` at `level` of `target` (bound): RGBA8, or RGBA16F for HDR texels.
void uploadImage(GLenum target, GLint level, const Image& img);

// glTexSubImage2D of `count` rows from row `first` of level 0 of `target` (bound), `width` RGBA texels
// each: uint8_t, or float for HDR (an image decoded strip by strip, io/image_loader.h's ImageSink).
void uploadRows(GLenum target, int width, int first, int count, bool hdr, const void* texels);

// Uploads `img` as a 2D texture; with `mipmaps` builds the chain with
// glGenerateMipmap, else limits it to level 0 (GL_TEXTURE_MAX_LEVEL = 0).
GpuTexture uploadTexture2D(const Image& img, bool mipmaps, const std::string& label);
// The same for an image file (or, with `bytes`, an image file's bytes that `path` names in errors),
// uploaded strip by strip as it is decoded. Throws AssetError.
GpuTexture uploadTextureFile(const std::string& path, const std::string* bytes, bool mipmaps, const std::string& label);

}  // namespace sp
