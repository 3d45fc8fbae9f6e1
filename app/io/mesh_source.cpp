#include "io/mesh_source.h"

#include <filesystem>

#include "geometry/builtin_meshes.h"
#include "geometry/tangent_space.h"
#include "io/model_loader.h"
#include "io/resource_paths.h"

namespace sp {

namespace fs = std::filesystem;

std::string resolveMeshPath(const std::string& source, const std::string& preset_dir,
                            const std::string& assets_dir) {
    if (isBuiltinMesh(source)) return {};
    return resolveAssetPath(source, preset_dir, assets_dir);
}

MeshData loadSceneMesh(const MeshSettings& settings, const std::string& preset_dir,
                       const std::string& assets_dir, std::vector<std::string>& warnings, bool tangents,
                       const ModelImportLimits& limits) {
    MeshData mesh;
    if (auto builtin = makeBuiltinMesh(settings.source, settings.resolution)) {
        mesh = std::move(*builtin);
    } else {
        std::string path = resolveMeshPath(settings.source, preset_dir, assets_dir);
        if (path.empty())
            throw AssetError(AssetError::Unresolved{}, settings.source,
                             "is neither a built-in (sphere, cube, plane, quad, triangle, torus, "
                             "cylinder) nor a file found relative to " +
                                 (preset_dir.empty() ? std::string(".") : preset_dir) + " or " + assets_dir);
        LoadedModel model = loadModelFile(path, limits);
        for (auto& w : model.warnings) warnings.push_back(path + ": warning: " + w);
        mesh = std::move(model.mesh);
    }
    // The course's order: the vertices first (weld), then their normals.
    if (settings.weld) weldVertices(mesh);
    if (settings.normals == MeshNormals::Smooth) computeSmoothNormals(mesh);
    if (settings.normals == MeshNormals::Flat) makeFlatNormals(mesh);
    if (effectiveFit(settings)) fitToUnitSphere(mesh);
    // Built-ins and imported models alike, when normal or parallax mapping needs them.
    if (tangents) computeTangents(mesh);
    return mesh;
}

}  // namespace sp
