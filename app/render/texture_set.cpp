#include "render/texture_set.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "io/image_loader.h"
#include "io/resource_paths.h"

namespace sp {

namespace {

GLint glFilter(TextureFilter f) {
    switch (f) {
        case TextureFilter::Nearest: return GL_NEAREST;
        case TextureFilter::Linear: return GL_LINEAR;
        case TextureFilter::NearestMipmapNearest: return GL_NEAREST_MIPMAP_NEAREST;
        case TextureFilter::LinearMipmapNearest: return GL_LINEAR_MIPMAP_NEAREST;
        case TextureFilter::NearestMipmapLinear: return GL_NEAREST_MIPMAP_LINEAR;
        case TextureFilter::LinearMipmapLinear: return GL_LINEAR_MIPMAP_LINEAR;
    }
    return GL_LINEAR;
}

GLint glWrap(WrapMode w) {
    switch (w) {
        case WrapMode::Repeat: return GL_REPEAT;
        case WrapMode::MirroredRepeat: return GL_MIRRORED_REPEAT;
        case WrapMode::ClampToEdge: return GL_CLAMP_TO_EDGE;
        case WrapMode::ClampToBorder: return GL_CLAMP_TO_BORDER;
    }
    return GL_REPEAT;
}

bool hasAnisotropy() {
    return epoxy_gl_version() >= 46 || epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic") ||
           epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic");
}

const char* slotKey(int i) {
    static const char* const kKeys[] = {"texture.diffuse", "texture.normal", "texture.height", "texture.specular"};
    return kKeys[i];
}

const std::string& slotSource(const TextureSettings& t, int i) {
    const std::string* sources[] = {&t.diffuse, &t.normal, &t.height, &t.specular};
    return *sources[i];
}

// A model's embedded image "*N": a compressed file's bytes (PNG, JPEG), or raw RGBA8 rows top first;
// null when the file has no such image.
const EmbeddedImage* findEmbedded(const EmbeddedTextures& e, const std::string& source) {
    size_t index = 0;
    for (size_t i = 1; i < source.size(); ++i) {
        if (!std::isdigit(static_cast<unsigned char>(source[i])) || index > 1u << 20) return nullptr;
        index = index * 10 + size_t(source[i] - '0');
    }
    return e.images && index < e.images->size() ? &(*e.images)[index] : nullptr;
}

const EmbeddedImage& embeddedImage(const EmbeddedTextures& e, const std::string& source, const std::string& name) {
    if (const EmbeddedImage* img = findEmbedded(e, source)) return *img;
    throw AssetError(name, "no such image in the file");
}

Image rawEmbeddedImage(const EmbeddedImage& img, const std::string& name) {
    if (img.width <= 0 || img.bytes.size() != size_t(img.width) * size_t(img.height) * 4)
        throw AssetError(name, "corrupt embedded image");
    Image out;
    out.width = img.width;
    out.height = img.height;
    out.rgba.resize(img.bytes.size());
    const size_t row = size_t(img.width) * 4;
    for (int y = 0; y < img.height; ++y)  // bottom row first, as the textures are
        std::memcpy(out.rgba.data() + size_t(y) * row, img.bytes.data() + size_t(img.height - 1 - y) * row, row);
    return out;
}

}  // namespace

int mipLevelCount(int width, int height) {
    return 1 + int(std::floor(std::log2(double(std::max({width, height, 1})))));
}

void uploadImage(GLenum target, GLint level, const Image& img) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (img.isHdr())
        glTexImage2D(target, level, GL_RGBA16F, img.width, img.height, 0, GL_RGBA, GL_FLOAT, img.hdr.data());
    else
        glTexImage2D(target, level, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
}

namespace {
// Level 0 is in place: builds the chain (or limits the texture to level 0) and sets its own state.
void finishTexture2D(GpuTexture& t, bool mipmaps, bool hdr) {
    t.bytes = textureBytes(t.width, t.height, hdr ? 8 : 4, mipmaps);
    glBindTexture(GL_TEXTURE_2D, t.texture.id());
    if (mipmaps) {
        glGenerateMipmap(GL_TEXTURE_2D);
        t.levels = mipLevelCount(t.width, t.height);
    }
    // Without mipmaps only level 0 exists, and the texture says so: a mipmap min
    // filter then reads level 0 (rather than GL's incomplete-texture black).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, t.levels - 1);
    // The texture's own state serves the UI's previews; the scene samples through the sampler object.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
}

// Uploads an image file's rows as they are decoded: the texture's storage is made from the header and
// filled strip by strip, so the whole image is never held on the CPU beside the GPU's copy (an
// 8192x8192 PNG: 256 MiB less at the peak).
class TextureUpload : public ImageSink {
public:
    TextureUpload(GpuTexture& t, bool mipmaps, const std::string& label) : t_(t), mipmaps_(mipmaps), label_(label) {}
    void begin(int width, int height, bool hdr) override {
        t_.texture = gl::makeTexture2D(label_);
        t_.width = width;
        t_.height = height;
        hdr_ = hdr;
        glBindTexture(GL_TEXTURE_2D, t_.texture.id());
        // Immutable storage of exactly the levels it will have: with glTexImage2D Mesa allocated
        // level 0 alone and then the whole chain again at glGenerateMipmap, both at once (592 MB at
        // the peak for an 8192x8192 texture whose chain is 341 MiB).
        glTexStorage2D(GL_TEXTURE_2D, mipmaps_ ? mipLevelCount(width, height) : 1, hdr ? GL_RGBA16F : GL_RGBA8, width,
                       height);
    }
    bool hdr() const { return hdr_; }
    void rows(int first, int count, const void* texels) override {
        glBindTexture(GL_TEXTURE_2D, t_.texture.id());
        uploadRows(GL_TEXTURE_2D, t_.width, first, count, hdr_, texels);
    }

private:
    GpuTexture& t_;
    bool mipmaps_;
    std::string label_;
    bool hdr_ = false;
};
}  // namespace

void uploadRows(GLenum target, int width, int first, int count, bool hdr, const void* texels) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(target, 0, 0, first, width, count, GL_RGBA, hdr ? GL_FLOAT : GL_UNSIGNED_BYTE, texels);
}

GpuTexture uploadTexture2D(const Image& img, bool mipmaps, const std::string& label) {
    GpuTexture t;
    t.texture = gl::makeTexture2D(label);
    t.width = img.width;
    t.height = img.height;
    glBindTexture(GL_TEXTURE_2D, t.texture.id());
    uploadImage(GL_TEXTURE_2D, 0, img);
    finishTexture2D(t, mipmaps, img.isHdr());
    return t;
}

GpuTexture uploadTextureFile(const std::string& path, const std::string* bytes, bool mipmaps, const std::string& label) {
    GpuTexture t;
    TextureUpload upload(t, mipmaps, label);
    if (bytes)
        decodeImageFromMemory(*bytes, path, upload);
    else
        decodeImageFile(path, upload);
    finishTexture2D(t, mipmaps, upload.hdr());
    return t;
}

TextureSet::TextureSet() : sampler_(gl::makeSampler("scene textures")) {
    if (hasAnisotropy()) glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max_anisotropy_);
    max_anisotropy_ = std::max(max_anisotropy_, 1.0f);
}

bool TextureCache::forget(const std::set<std::string>& files) {
    const size_t before = entries_.size();
    for (auto it = entries_.begin(); it != entries_.end();)
        it = !it->second->watch.empty() && files.count(it->second->watch) ? entries_.erase(it) : std::next(it);
    return entries_.size() != before;
}

void TextureCache::prune() {
    for (auto it = entries_.begin(); it != entries_.end();) it = it->second.use_count() == 1 ? entries_.erase(it) : std::next(it);
}

namespace {

// Slot `i`'s image: the model file's embedded one ("*N"), a built-in, or a file; a missing or broken
// one is the missing-texture pattern, with the reason in `error` and the file to watch for its return.
GpuTexture loadSlot(const std::string& source, const std::string& path, int i, bool mipmaps, const std::string& preset_dir,
                    const std::string& assets_dir, const EmbeddedTextures* embedded) {
    const bool inside = embedded && source.size() > 1 && source[0] == '*';
    GpuTexture t;
    std::string error;
    try {
        if (inside) {
            const std::string name = embedded->owner + " (embedded image " + source.substr(1) + ")";
            const EmbeddedImage& img = embeddedImage(*embedded, source, name);
            t = img.height == 0 ? uploadTextureFile(name, &img.bytes, mipmaps, slotKey(i))
                                : uploadTexture2D(rawEmbeddedImage(img, name), mipmaps, slotKey(i));
        } else if (auto builtin = makeProceduralTexture(source, TextureRole(i))) {
            t = uploadTexture2D(*builtin, mipmaps, slotKey(i));
        } else if (path.empty()) {
            error = source + " is neither a built-in (checker, uv_grid, bricks, noise) nor a file found relative to " +
                    (preset_dir.empty() ? std::string(".") : preset_dir) + " or " + assets_dir;
        } else {
            t = uploadTextureFile(path, nullptr, mipmaps, slotKey(i));
        }
    } catch (const AssetError& e) {
        error = e.what();
    }
    if (!error.empty()) t = uploadTexture2D(makeMissingTexture(), mipmaps, slotKey(i));
    // A missing file is watched where the preset's folder would hold it: creating it loads it.
    if (inside) {
        t.watch = embedded->owner;
    } else if (path.empty() && !isBuiltinTexture(source)) {
        std::filesystem::path p(source);
        t.watch = (p.is_absolute() ? p : std::filesystem::path(preset_dir) / p).lexically_normal().string();
    } else {
        t.watch = path;
    }
    t.error = error;
    return t;
}

// What slot `source` will take on the GPU, from its file's header before anything is decoded (RGBA16F
// for a Radiance file, else RGBA8); 0 when only making it tells (a built-in, a raw embedded image).
size_t expectedBytes(const std::string& source, const std::string& path, bool inside, bool mipmaps,
                     const EmbeddedTextures* embedded) {
    long long w = 0, h = 0;
    // Over the image limits the loader refuses it for its size, which says more than the budget would.
    if (inside) {
        const EmbeddedImage* img = findEmbedded(*embedded, source);
        if (!img || img->height != 0 || !headerImageSize(img->bytes.substr(0, 64 * 1024), w, h) || tooLarge(w, h)) return 0;
        return textureBytes(w, h, 4, mipmaps);
    }
    if (path.empty()) return 0;
    const auto size = imageFileSize(path);
    if (!size || tooLarge(size->first, size->second)) return 0;
    return textureBytes(size->first, size->second, isRadianceFile(path) ? 8 : 4, mipmaps);
}

}  // namespace

// The "mip_levels" view samples a texture of the diffuse texture's size whose every level is one colour.
void TextureSet::prepareMipLevels(bool mipmaps) {
    const GpuTexture* d = slot(TextureRole::Diffuse);
    const int w = d ? d->width : 256, h = d ? d->height : 256;
    std::string key = std::to_string(w) + "x" + std::to_string(h) + (mipmaps ? "m" : "");
    if (key == mip_levels_key_) return;
    mip_levels_key_ = key;
    mip_levels_ = GpuTexture{};
    mip_levels_.texture = gl::makeTexture2D("mip level colours");
    mip_levels_.width = w;
    mip_levels_.height = h;
    mip_levels_.levels = mipmaps ? mipLevelCount(w, h) : 1;
    glBindTexture(GL_TEXTURE_2D, mip_levels_.texture.id());
    for (int level = 0; level < mip_levels_.levels; ++level)
        uploadImage(GL_TEXTURE_2D, level, makeMipLevelImage(std::max(w >> level, 1), std::max(h >> level, 1), level));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, mip_levels_.levels - 1);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void TextureSet::prepare(const TextureSettings& ts, DebugView view, const std::string& preset_dir,
                         const std::string& assets_dir, const std::string& key_prefix, TextureCache& cache,
                         SceneMemory& memory, std::vector<AssetProblem>& errors, std::vector<std::string>& warnings,
                         const EmbeddedTextures* embedded) {
    for (int i = 0; i < kSlots; ++i) {
        Slot& slot = slots_[size_t(i)];
        const std::string& source = slotSource(ts, i);
        // "*N": the N-th image inside the model file.
        const bool inside = embedded && source.size() > 1 && source[0] == '*';
        std::string path = source.empty() || isBuiltinTexture(source) ? ""
                           : inside                                   ? embedded->owner + source
                                                                      : resolveAssetPath(source, preset_dir, assets_dir);
        // A built-in's image depends on the slot (bricks: colour, normal or height).
        std::string key = source.empty() ? ""
                                         : source + "|" + path + "|" + (ts.mipmaps ? "1" : "0") +
                                               (isBuiltinTexture(source) ? "|" + std::to_string(i) : "");
        if (key.empty()) {
            if (slot.gpu) ++generation_;
            slot = Slot{};
            continue;
        }
        // Counted against the scene's budget before it is read: from the header when not yet loaded.
        std::shared_ptr<const GpuTexture> gpu = cache.find(key);
        const size_t expected = gpu ? gpu->bytes : expectedBytes(source, path, inside, ts.mipmaps, embedded);
        std::string refused = expected ? memory.charge(key, expected) : "";
        if (refused.empty()) {
            gpu = cache.get(key, [&] { return loadSlot(source, path, i, ts.mipmaps, preset_dir, assets_dir, embedded); });
            if (!expected) refused = memory.charge(key, gpu->bytes);
        }
        if (!refused.empty()) {
            // Not cached: once the budget allows it (another texture dropped, a larger limit) it loads.
            auto standin = std::make_shared<GpuTexture>(uploadTexture2D(makeMissingTexture(), ts.mipmaps, slotKey(i)));
            standin->watch = path;
            standin->error = (path.empty() ? source : path) + ": " + refused;
            gpu = standin;
        }
        if (gpu != slot.gpu) ++generation_;
        slot.key = key;
        slot.gpu = gpu;
        if (!gpu->error.empty()) errors.push_back({key_prefix + slotKey(i), gpu->error});
    }

    if (view == DebugView::MipLevels) prepareMipLevels(ts.mipmaps);

    const bool any = std::any_of(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.key.empty(); });
    if ((any || view == DebugView::MipLevels) && usesMipmaps(ts.min_filter) && !ts.mipmaps)
        warnings.push_back("warning: " + key_prefix + "texture.min_filter = \"" + toString(ts.min_filter) +
                           "\" reads mip levels, but texture.mipmaps = false builds none: only level 0 exists, "
                           "so it samples level 0 alone");
    if (ts.anisotropy > max_anisotropy_)
        warnings.push_back("warning: " + key_prefix + "texture.anisotropy = " + std::to_string(int(ts.anisotropy)) +
                           " exceeds this driver's maximum; using " + std::to_string(int(max_anisotropy_)));
}

void TextureSet::bind(const TextureSettings& t) const {
    const GLuint s = sampler_.id();
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, glFilter(t.mag_filter));
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, glFilter(t.min_filter));
    glSamplerParameterf(s, GL_TEXTURE_LOD_BIAS, t.lod_bias);
    glSamplerParameterf(s, GL_TEXTURE_MIN_LOD, t.min_lod);
    glSamplerParameterf(s, GL_TEXTURE_MAX_LOD, t.max_lod);
    if (max_anisotropy_ > 1.0f)
        glSamplerParameterf(s, GL_TEXTURE_MAX_ANISOTROPY, std::min(t.anisotropy, max_anisotropy_));
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, glWrap(t.wrap_s));
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, glWrap(t.wrap_t));
    glSamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, t.border_color.data());
    for (int i = 0; i < kSlots; ++i) {
        if (slots_[size_t(i)].key.empty()) continue;
        glActiveTexture(GLenum(GL_TEXTURE0 + i));
        glBindTexture(GL_TEXTURE_2D, slots_[size_t(i)].gpu->texture.id());
        glBindSampler(GLuint(i), s);
    }
    if (mip_levels_.texture) {
        glActiveTexture(GL_TEXTURE0 + kUnitMipLevels);
        glBindTexture(GL_TEXTURE_2D, mip_levels_.texture.id());
        glBindSampler(kUnitMipLevels, s);
    }
    glActiveTexture(GL_TEXTURE0);
}

void TextureSet::unbind() const {
    // ImGui's backend draws with unit 0 and the texture's own state: no sampler may stay bound.
    for (GLuint unit = 0; unit <= GLuint(kUnitMipLevels); ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindSampler(unit, 0);
    }
    glActiveTexture(GL_TEXTURE0);
}

const GpuTexture* TextureSet::slot(TextureRole role) const {
    const Slot& s = slots_[size_t(role)];
    return s.key.empty() ? nullptr : s.gpu.get();
}

std::set<std::string> TextureSet::files() const {
    std::set<std::string> out;
    for (const Slot& s : slots_)
        if (s.gpu && !s.gpu->watch.empty()) out.insert(s.gpu->watch);
    return out;
}

}  // namespace sp
