#include "io/mesh_source.h"

#include <filesystem>

#include "geometry/builtin_meshes.h"
#include "io/model_loader.h"

namespace sp {

namespace fs = std::filesystem;

std::string resolveMeshPath(const std::string& source, const std::string& preset_dir,
                            const std::string& assets_dir) {
    if (isBuiltinMesh(source)) return {};
    std::error_code ec;
    fs::path p(source);
    if (p.is_absolute()) return fs::exists(p, ec) ? p.string() : std::string();
    for (const std::string& dir : {preset_dir, assets_dir}) {
        if (dir.empty()) continue;
        fs::path candidate = fs::path(dir) / p;
        if (fs::exists(candidate, ec)) return candidate.lexically_normal().string();
    }
    return {};
}

MeshData loadSceneMesh(const MeshSettings& settings, const std::string& preset_dir,
                       const std::string& assets_dir, std::vector<std::string>& warnings) {
    MeshData mesh;
    if (auto builtin = makeBuiltinMesh(settings.source, settings.resolution)) {
        mesh = std::move(*builtin);
    } else {
        std::string path = resolveMeshPath(settings.source, preset_dir, assets_dir);
        if (path.empty())
            throw AssetError(settings.source,
                             "mesh.source is neither a built-in (sphere, cube, plane, quad, triangle, torus, "
                             "cylinder) nor a file found relative to " +
                                 (preset_dir.empty() ? std::string(".") : preset_dir) + " or " + assets_dir);
        LoadedModel model = loadModelFile(path);
        for (auto& w : model.warnings) warnings.push_back(path + ": warning: " + w);
        mesh = std::move(model.mesh);
    }
    if (effectiveFit(settings)) fitToUnitSphere(mesh);
    return mesh;
}

}  // namespace sp
