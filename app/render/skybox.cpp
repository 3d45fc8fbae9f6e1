#include "render/skybox.h"

#include <array>
#include <cctype>
#include <filesystem>

#include <glm/gtc/type_ptr.hpp>

#include "io/image_loader.h"
#include "io/resource_paths.h"
#include "render/texture_set.h"
#include "texture/procedural_textures.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

// Decodes one face straight into its place in the cube map, strip by strip.
class CubeFaceUpload : public ImageSink {
public:
    CubeFaceUpload(GLenum face, int size, const std::string& file) : face_(face), size_(size), file_(file) {}
    void begin(int width, int height, bool hdr) override {
        if (width != size_ || height != size_) throw AssetError(file_, "its size changed since its header was read");
        hdr_ = hdr;
    }
    void rows(int first, int count, const void* texels) override { uploadRows(face_, size_, first, count, hdr_, texels); }

private:
    GLenum face_;
    int size_;
    std::string file_;
    bool hdr_ = false;
};

// The six faces of a folder (px.* ... nz.*, whatever the extension): their headers are read and checked
// (square, of one size) and counted against the scene's budget before any is decoded; then each is
// decoded into its face of a cube map of immutable storage, one face's strip at a time in memory.
gl::Texture loadFolder(const std::string& folder, const std::string& source, std::vector<std::string>& files,
                       SceneMemory& memory, const std::string& key, size_t& bytes) {
    std::array<std::string, 6> found;
    long long size = 0;
    bool hdr = false;
    for (int f = 0; f < 6; ++f) {
        found[size_t(f)] = cubeFaceFile(folder, kCubeFaceNames[f]);
        if (found[size_t(f)].empty())
            throw AssetError(folder, std::string("no ") + kCubeFaceNames[f] +
                                         ".* image in this folder (it needs px, nx, py, ny, pz, nz)");
        files.push_back(found[size_t(f)]);
        const auto wh = imageFileSize(found[size_t(f)]);
        if (!wh) loadImageFile(found[size_t(f)]);  // throws the reader's own reason
        if (!wh) throw AssetError(found[size_t(f)], "not a readable image");
        if (wh->first != wh->second) throw AssetError(found[size_t(f)], "a cube map face must be square");
        if (f == 0) size = wh->first;
        if (wh->first != size)
            throw AssetError(found[size_t(f)], "every cube map face must have the size of px (" + std::to_string(size) + ")");
        if (size > kMaxImageDimension) throw AssetError(found[size_t(f)], "a face over the texture limit of " + std::to_string(kMaxImageDimension) + " texels a side");
        hdr = hdr || isRadianceFile(found[size_t(f)]);
    }
    bytes = 6 * textureBytes(size, size, hdr ? 8 : 4, true);
    if (std::string refused = memory.charge(key, bytes); !refused.empty()) throw AssetError(folder, refused);
    gl::Texture cube = gl::makeTextureCube("skybox " + source);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube.id());
    glTexStorage2D(GL_TEXTURE_CUBE_MAP, mipLevelCount(int(size), int(size)), hdr ? GL_RGBA16F : GL_RGBA8, GLsizei(size), GLsizei(size));
    for (int f = 0; f < 6; ++f) {
        CubeFaceUpload upload(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), int(size), found[size_t(f)]);
        decodeImageFile(found[size_t(f)], upload, ImageRows::TopDown);
    }
    return cube;
}

}  // namespace

std::string cubeFaceFile(const std::string& folder, const char* face) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (entry.is_regular_file(ec) && entry.path().stem() == face) return entry.path().string();
    return {};
}

bool isCubeMapFolder(const std::string& folder) {
    for (const char* face : kCubeFaceNames)
        if (cubeFaceFile(folder, face).empty()) return false;
    return true;
}

Skybox::Skybox() : vao_(gl::makeVertexArray("skybox")) {}

void Skybox::prepare(const SkyboxSettings& settings, const std::string& preset_dir, const std::string& assets_dir,
                     SceneMemory& memory, std::vector<AssetProblem>& errors) {
    const std::string& source = settings.source;
    std::string folder = source.empty() || source == "gradient" ? "" : resolveAssetPath(source, preset_dir, assets_dir);
    std::string key = source.empty() ? "" : source + "|" + folder;
    if (key == key_) {
        if (!error_.empty()) errors.push_back({"skybox.source", error_});
        if (cube_) memory.charge(key_, bytes_);  // counted by every prepare, as the textures are
        return;
    }
    key_ = key;
    error_.clear();
    if (source.empty()) {
        cube_.reset();
        files_.clear();
        return;
    }
    std::vector<std::string> files;
    gl::Texture cube;
    size_t bytes = 0;
    try {
        if (source == "gradient") {
            const std::array<Image, 6> faces = makeGradientSkybox(128);
            cube = gl::makeTextureCube("skybox " + source);
            glBindTexture(GL_TEXTURE_CUBE_MAP, cube.id());
            for (int f = 0; f < 6; ++f) uploadImage(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, faces[size_t(f)]);
            bytes = 6 * textureBytes(faces[0].width, faces[0].height, 4, true);
            memory.charge(key, bytes);
        } else if (folder.empty()) {
            throw AssetError(AssetError::Unresolved{}, source, "is neither \"gradient\" nor a folder found relative to " +
                                         (preset_dir.empty() ? std::string(".") : preset_dir) + " or " + assets_dir);
        } else if (!fs::is_directory(folder)) {
            throw AssetError(folder, "skybox.source must be a folder with px/nx/py/ny/pz/nz images");
        } else {
            cube = loadFolder(folder, source, files, memory, key, bytes);
        }
    } catch (const AssetError& e) {
        error_ = e.what();
        errors.push_back({"skybox.source", error_});
        files_ = files;  // watch what was found, so fixing a face reloads
        glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
        return;
    }
    files_ = files;
    cube_ = std::move(cube);
    bytes_ = bytes;
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_.id());
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
}

void Skybox::draw(const CachedProgram& program, const glm::mat4& view, const glm::mat4& projection) const {
    if (!cube_) return;
    // Rotation only: the sky is infinitely far, so the camera's position does not move it.
    const glm::mat4 rotation = glm::mat4(glm::mat3(view));
    const glm::mat4 inverse = glm::inverse(projection * rotation);
    glUseProgram(program.id());
    glUniformMatrix4fv(program.location(UniformId::SkyboxInverseViewProjection), 1, GL_FALSE, glm::value_ptr(inverse));
    glUniform1i(program.location(UniformId::EnvironmentMap), kUnitEnvironment);
    bind();
    glDepthMask(GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
}

int Skybox::faceSize() const {
    if (!cube_) return 0;
    GLint size = 0;
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_.id());
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_TEXTURE_WIDTH, &size);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    return size;
}

std::optional<glm::vec3> Skybox::texel(int face, int column, int row) const {
    const int size = faceSize();
    if (!cube_ || epoxy_gl_version() < 45 || face < 0 || face >= 6 || column < 0 || row < 0 || column >= size || row >= size)
        return std::nullopt;
    float rgba[4] = {0, 0, 0, 0};
    // A cube map's faces are its layers, in GL's order.
    glGetTextureSubImage(cube_.id(), 0, column, row, face, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof rgba, rgba);
    return glm::vec3(rgba[0], rgba[1], rgba[2]);
}

void Skybox::bind() const {
    glActiveTexture(GL_TEXTURE0 + kUnitEnvironment);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_.id());
    glActiveTexture(GL_TEXTURE0);
}

void Skybox::unbind() const {
    glActiveTexture(GL_TEXTURE0 + kUnitEnvironment);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    glActiveTexture(GL_TEXTURE0);
}

bool Skybox::reloadChanged(const std::set<std::string>& files) {
    for (const std::string& f : files_)
        if (files.count(f)) {
            key_.clear();
            return true;
        }
    return false;
}

}  // namespace sp
