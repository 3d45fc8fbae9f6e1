// The meshes on the GPU, one per distinct [mesh] (source, file, resolution, fit, normals, weld),
// shared by every object that asks for it, and the model files that load on worker threads while
// the window keeps drawing (setAsyncLoads). The renderer asks for each object's mesh in prepare()
// and draws what it is given; the cache never draws.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "geometry/mesh_analysis.h"
#include "io/load_progress.h"
#include "io/model_loader.h"
#include "platform/gl_context.h"
#include "render/gpu_mesh.h"
#include "render/scene_memory.h"
#include "scene/file_material.h"
#include "scene/scene.h"

namespace sp {

// The mesh inspector's view of an object's mesh (Stats panel, --mesh-info).
struct MeshInfo {
    std::string source;  // mesh.source
    std::string path;    // the model file; "" for a built-in
    bool analyzed = false;  // `report`'s edges and defects were computed (setAnalyzeMeshes)
    MeshReport report;
    MeshOrigin origin;   // what the file gave
    LoadPhases phases;
    MeshFit fit;         // report's bounds are the drawn mesh's: p_file = p / fit.scale + fit.centre
    std::vector<std::string> materials;  // the file's, one per part; empty when drawn with the preset's
};

// The background loads of setAsyncLoads, for a progress bar.
struct LoadingStatus {
    bool active = false;
    std::string file;        // the first of them
    LoadPhase phase = LoadPhase::Read;
    float fraction = -1.0f;  // of the phase; -1 unknown
    double seconds = 0.0;    // since it started
    int loads = 0;           // how many are under way
};

// A model file's own materials and the images inside it (scene/file_material.h).
struct ModelMaterials {
    std::string path;
    std::vector<FileMaterial> materials;
    std::vector<EmbeddedImage> images;
};

// A mesh as loaded for one combination of [mesh] keys, shared by the objects that ask for it.
struct MeshEntry {
    std::shared_ptr<GpuMesh> mesh;
    bool tangents = false;  // computed only when a program reads them: 25 ms for a 66k-vertex sphere
    std::string path;       // the model file, "" for built-ins
    std::shared_ptr<const ModelMaterials> materials;  // null when drawn with the preset's
    std::vector<std::string> dependencies;            // the other files its import read (MTL, .bin)
    std::shared_ptr<const MeshInfo> info;
    size_t bytes = 0;  // its GPU buffers (render/scene_memory.h)
};

// What asking for an object's mesh gave.
struct MeshRequest {
    const MeshEntry* entry = nullptr;  // the mesh to draw; null: keep drawing the last one (or none)
    std::optional<std::string> error;  // why it cannot be had (the file's message)
    bool loading = false;              // a background load was started for it
    bool cancelled = false;            // its load was cancelled by the user (F5 loads it again)
    std::string path;                  // the model file, "" for a built-in
};

class MeshCache {
public:
    MeshCache(std::string assets_dir, ModelImportLimits limits);
    ~MeshCache();  // abandons background loads and waits for their threads
    MeshCache(const MeshCache&) = delete;
    MeshCache& operator=(const MeshCache&) = delete;

    void setAsyncLoads(bool on) { async_ = on; }
    void setUploadContext(SharedUploadContext* context) { upload_context_ = context; }
    void setAnalyzeMeshes(bool on) { analyze_ = on; }
    // The scene memory budget each request is counted against (the renderer's; none: no budget).
    void setMemory(SceneMemory* memory) { memory_ = memory; }
    using LoadObserver = std::function<void(const std::string& file, LoadPhase, float fraction, double seconds)>;
    void setLoadObserver(LoadObserver observer) { observer_ = std::move(observer); }

    // One prepare(): begin, request each object's mesh, end. A mesh that failed is tried once per prepare;
    // `warnings` gets the loaders' warnings.
    void beginPrepare();
    MeshRequest request(const MeshSettings& mesh, const std::string& preset_dir, bool tangents,
                        std::vector<std::string>& warnings);
    // Loads no object asked for are dropped, the warnings of finished loads handed over, and the meshes
    // no object holds any more freed.
    void endPrepare(std::vector<std::string>& warnings);

    // Each frame, on the GL thread: uploads finished loads in slices; whether one became ready.
    bool pollLoads();
    LoadingStatus loading() const;
    void cancelLoads();

    // Live reload: meshes read from (or through) `files` are dropped, failed loads of them forgotten.
    bool reloadChanged(const std::set<std::string>& files);
    void reloadAll();
    size_t size() const { return meshes_.size(); }

private:
    struct LoadJob;
    void startLoad(const std::string& key, const MeshSettings& settings, const std::string& path,
                   const std::string& preset_dir, bool tangents);
    // `report`: the mesh inspector's analysis when already made (on the worker thread), else made here.
    MeshEntry makeEntry(const MeshSettings& settings, const std::string& path, LoadedModel& model,
                        std::shared_ptr<GpuMesh> gpu, double upload_seconds,
                        const std::optional<MeshReport>& report = std::nullopt) const;
    const MeshEntry* loadNow(const std::string& key, const MeshSettings& mesh, const std::string& path,
                             const std::string& preset_dir, bool tangents, std::vector<std::string>& warnings);

    std::string assets_dir_;
    ModelImportLimits limits_;
    bool async_ = false, analyze_ = false;
    SharedUploadContext* upload_context_ = nullptr;
    SceneMemory* memory_ = nullptr;
    std::mutex upload_mutex_;  // one worker at a time holds the upload context
    LoadObserver observer_;
    std::map<std::string, MeshEntry> meshes_;               // by source | path | resolution | fit | normals | weld
    std::map<std::string, std::unique_ptr<LoadJob>> jobs_;  // by mesh key
    std::vector<std::unique_ptr<LoadJob>> retired_jobs_;    // dropped, their threads not yet ended
    std::map<std::string, std::string> load_errors_;        // background loads that failed, by key
    std::set<std::string> cancelled_;                       // keys whose load the user cancelled
    std::vector<std::string> load_warnings_;                // of finished loads, for the next report
    std::map<std::string, std::string> failed_now_;         // this prepare's load errors, once per mesh
    std::set<std::string> wanted_loads_;                    // background loads this prepare's objects ask for
};

}  // namespace sp
