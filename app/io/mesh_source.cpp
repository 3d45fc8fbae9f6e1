#include "io/mesh_source.h"

#include <algorithm>
#include <chrono>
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

LoadedModel loadSceneMesh(const MeshSettings& settings, const std::string& preset_dir,
                          const std::string& assets_dir, std::vector<std::string>& warnings, bool tangents,
                          const ModelImportLimits& limits, LoadProgress* progress) {
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
    auto t0 = Clock::now();
    LoadedModel model;
    if (auto builtin = makeBuiltinMesh(settings.source, settings.resolution)) {
        model.mesh = std::move(*builtin);
    } else {
        std::string path = resolveMeshPath(settings.source, preset_dir, assets_dir);
        if (path.empty())
            throw AssetError(AssetError::Unresolved{}, settings.source,
                             "is neither a built-in (sphere, cube, plane, quad, triangle, torus, "
                             "cylinder) nor a file found relative to " +
                                 (preset_dir.empty() ? std::string(".") : preset_dir) + " or " + assets_dir);
        model = loadModelFile(path, limits, progress);
        for (auto& w : model.warnings) warnings.push_back(path + ": warning: " + w);
        model.warnings.clear();
        if (settings.materials == MeshMaterials::Preset) {
            model.mesh.parts.clear();
            model.materials.clear();
            model.images.clear();
        }
    }
    MeshData& mesh = model.mesh;
    model.phases.import = since(t0);
    auto phase = [&](LoadPhase p) {
        if (!progress) return;
        if (progress->cancel) throw LoadCancelled(settings.source);
        progress->set(p);
    };
    phase(LoadPhase::Normals);
    t0 = Clock::now();
    if (settings.normals != MeshNormals::File) model.origin.normals = false;
    // The course's order: the vertices first (weld), then their normals. Both keep the triangles' order,
    // so the parts stay valid.
    if (settings.weld) weldVertices(mesh);
    if (settings.normals == MeshNormals::Smooth) computeSmoothNormals(mesh);
    if (settings.normals == MeshNormals::Flat) makeFlatNormals(mesh);
    if (effectiveFit(settings)) model.fit = fitToUnitSphere(mesh);
    // Built-ins and imported models alike, when normal or parallax mapping needs them.
    // A file material with a normal map reads them too.
    model.phases.normals = since(t0);
    phase(LoadPhase::Tangents);
    t0 = Clock::now();
    model.tangents = tangents || std::any_of(model.materials.begin(), model.materials.end(),
                                             [](const FileMaterial& m) { return !m.normal_map.empty(); });
    if (model.tangents) computeTangents(mesh);
    model.phases.tangents = since(t0);
    return model;
}

}  // namespace sp
