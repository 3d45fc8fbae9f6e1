// The skybox: a cube map drawn behind everything, and the environment that
// [environment] reflect mixes into the surface colour.
//
// Sources: "gradient" (built in: texture/procedural_textures.h) or a folder
// holding px, nx, py, ny, pz, nz images (any format the image loader reads,
// square and of one size; stored top row first, as cube map files are).
// It is drawn first, as a full-screen triangle at the far plane with depth
// writes off, so whatever the scene draws lands in front of it.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_objects.h"
#include "io/asset_error.h"
#include "render/program_cache.h"
#include "render/scene_memory.h"
#include "scene/scene.h"

namespace sp {

// The cube faces a skybox folder holds, in GL's order (+X, -X, +Y, -Y, +Z, -Z).
inline constexpr const char* kCubeFaceNames[6] = {"px", "nx", "py", "ny", "pz", "nz"};
// The file of face `face` in `folder`, whatever its extension; "" when there is none.
std::string cubeFaceFile(const std::string& folder, const char* face);
// Whether `folder` holds all six faces.
bool isCubeMapFolder(const std::string& folder);

class Skybox {
public:
    Skybox();

    // Loads the cube map when [skybox] source changes; on error the previous
    // one stays and `errors` says why ("file: message").
    // Its faces count against the scene's `memory` budget, from their headers before they are read.
    void prepare(const SkyboxSettings& settings, const std::string& preset_dir, const std::string& assets_dir,
                 SceneMemory& memory, std::vector<AssetProblem>& errors);

    bool ready() const { return bool(cube_); }
    // Binds the cube map to its unit (kUnitEnvironment), or unbinds it.
    void bind() const;
    void unbind() const;

    // Draws the sky with `program` (shaders/skybox.*) for a camera whose
    // view matrix rotation and projection are given.
    void draw(const CachedProgram& program, const glm::mat4& view, const glm::mat4& projection) const;

    // The faces' size in texels (0 when none is loaded), and one texel of level 0 of face `face`
    // (+X, -X, +Y, -Y, +Z, -Z), read back for the pixel inspector; nullopt without GL 4.5's
    // glGetTextureSubImage.
    int faceSize() const;
    std::optional<glm::vec3> texel(int face, int column, int row) const;

    std::set<std::string> files() const { return {files_.begin(), files_.end()}; }
    bool reloadChanged(const std::set<std::string>& files);
    void reloadAll() { key_.clear(); }

private:
    std::string key_;  // source | resolved folder; "" = none loaded
    std::string error_;
    gl::Texture cube_;
    gl::VertexArray vao_;  // empty: the triangle comes from gl_VertexID
    std::vector<std::string> files_;
    size_t bytes_ = 0;  // the cube map's levels, for the budget
};

}  // namespace sp
