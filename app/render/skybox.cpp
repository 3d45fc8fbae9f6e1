#include "render/skybox.h"

#include <array>
#include <filesystem>

#include <glm/gtc/type_ptr.hpp>

#include "io/image_loader.h"
#include "io/resource_paths.h"
#include "render/texture_set.h"
#include "texture/procedural_textures.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

// The six faces of a folder: px.* ... nz.*, whatever the extension.
std::array<Image, 6> loadFolder(const std::string& folder, std::vector<std::string>& files) {
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        const std::string found = cubeFaceFile(folder, kCubeFaceNames[f]);
        if (found.empty())
            throw AssetError(folder, std::string("no ") + kCubeFaceNames[f] +
                                         ".* image in this folder (it needs px, nx, py, ny, pz, nz)");
        files.push_back(found);
        faces[size_t(f)] = loadImageFile(found, ImageRows::TopDown);
        const Image& img = faces[size_t(f)];
        if (img.width != img.height) throw AssetError(found, "a cube map face must be square");
        if (img.width != faces[0].width)
            throw AssetError(found, "every cube map face must have the size of px (" + std::to_string(faces[0].width) + ")");
    }
    return faces;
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
                     std::vector<AssetProblem>& errors) {
    const std::string& source = settings.source;
    std::string folder = source.empty() || source == "gradient" ? "" : resolveAssetPath(source, preset_dir, assets_dir);
    std::string key = source.empty() ? "" : source + "|" + folder;
    if (key == key_) {
        if (!error_.empty()) errors.push_back({"skybox.source", error_});
        return;
    }
    key_ = key;
    error_.clear();
    if (source.empty()) {
        cube_.reset();
        files_.clear();
        return;
    }
    std::array<Image, 6> faces;
    std::vector<std::string> files;
    try {
        if (source == "gradient") {
            faces = makeGradientSkybox(128);
        } else if (folder.empty()) {
            throw AssetError(AssetError::Unresolved{}, source, "is neither \"gradient\" nor a folder found relative to " +
                                         (preset_dir.empty() ? std::string(".") : preset_dir) + " or " + assets_dir);
        } else if (!fs::is_directory(folder)) {
            throw AssetError(folder, "skybox.source must be a folder with px/nx/py/ny/pz/nz images");
        } else {
            faces = loadFolder(folder, files);
        }
    } catch (const AssetError& e) {
        error_ = e.what();
        errors.push_back({"skybox.source", error_});
        files_ = files;  // watch what was found, so fixing a face reloads
        return;
    }
    files_ = files;
    cube_ = gl::makeTextureCube("skybox " + source);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_.id());
    for (int f = 0; f < 6; ++f) uploadImage(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, faces[size_t(f)]);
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
