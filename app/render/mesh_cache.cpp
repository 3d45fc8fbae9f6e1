#include "render/mesh_cache.h"

#include "geometry/builtin_meshes.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>

#include <epoxy/gl.h>

#include "io/mesh_source.h"

namespace sp {

// A model loading on a worker thread (setAsyncLoads).
struct MeshCache::LoadJob {
    std::string key, path, preset_dir;
    MeshSettings settings;
    bool tangents = false;
    LoadProgress progress;
    std::thread worker;
    std::atomic<bool> finished{false};
    bool abandoned = false;  // no object asks for it any more: dropped without a trace
    std::optional<LoadedModel> model;
    std::optional<MeshReport> report;  // the inspector's, made on the worker thread
    bool analyze = false;
    std::string error;
    std::vector<std::string> warnings;
    std::optional<GpuMesh::Buffers> buffers;  // uploaded by the worker (upload context)
    std::shared_ptr<GpuMesh> gpu;  // being uploaded, in slices
    size_t uploaded = 0;
    double upload_seconds = 0.0;
    std::chrono::steady_clock::time_point started;
};

MeshCache::MeshCache(std::string assets_dir, ModelImportLimits limits)
    : assets_dir_(std::move(assets_dir)), limits_(limits) {}

MeshCache::~MeshCache() {
    for (auto& [key, job] : jobs_) job->progress.cancel = true;
    for (auto& job : retired_jobs_) job->progress.cancel = true;
    for (auto& [key, job] : jobs_)
        if (job->worker.joinable()) job->worker.join();
    for (auto& job : retired_jobs_)
        if (job->worker.joinable()) job->worker.join();
}

void MeshCache::beginPrepare() {
    failed_now_.clear();
    wanted_loads_.clear();
}

namespace {
// What a built-in will take, before it is built: its vertices (three a triangle with flat normals) and
// its indices. 0 for a model file, counted once its import says.
size_t expectedBuiltinBytes(const MeshSettings& m) {
    const std::optional<MeshSize> size = builtinMeshSize(m.source, m.resolution);
    if (!size) return 0;
    const size_t vertices = m.normals == MeshNormals::Flat ? 3 * size->triangles : size->vertices;
    return vertices * sizeof(Vertex) + 3 * size->triangles * sizeof(uint32_t);
}

std::string builtinName(const MeshSettings& m) {
    const std::optional<MeshSize> size = builtinMeshSize(m.source, m.resolution);
    return size && size->triangles > 12 ? m.source + " at resolution " + std::to_string(m.resolution) : m.source;
}
}  // namespace

MeshRequest MeshCache::request(const MeshSettings& m, const std::string& preset_dir, bool tangents,
                               std::vector<std::string>& warnings) {
    MeshRequest r;
    r.path = resolveMeshPath(m.source, preset_dir, assets_dir_);
    const std::string key = m.source + "|" + r.path + "|" + std::to_string(isBuiltinMesh(m.source) ? m.resolution : 0) +
                            "|" + (effectiveFit(m) ? "fit" : "") + "|" + toString(m.normals) + "|" + (m.weld ? "weld" : "");
    // With tangents when any object of this mesh reads them: one upload serves all.
    auto found = meshes_.find(key);
    const bool with_tangents = tangents || (found != meshes_.end() && found->second.tangents);
    const bool builtin = isBuiltinMesh(m.source);
    const size_t expected = found != meshes_.end() ? found->second.bytes : builtin ? expectedBuiltinBytes(m) : 0;
    if (memory_ && (found != meshes_.end() || builtin)) {
        if (std::string refused = memory_->charge(key, expected); !refused.empty()) {
            r.error = (builtin ? builtinName(m) : r.path) + ": its mesh " + refused;
            return r;
        }
    }
    if (found != meshes_.end() && (found->second.tangents || !tangents)) {
        r.entry = &found->second;
    } else if (auto failed = failed_now_.find(key); failed != failed_now_.end()) {
        r.error = failed->second;
    } else if (async_ && !r.path.empty()) {
        // A model file loads in the background; the object draws its last mesh meanwhile.
        wanted_loads_.insert(key);
        if (auto e = load_errors_.find(key); e != load_errors_.end()) {
            r.error = e->second;
        } else if (cancelled_.count(key)) {
            r.cancelled = true;
        } else {
            startLoad(key, m, r.path, preset_dir, with_tangents);
            r.loading = true;
        }
    } else {
        try {
            r.entry = loadNow(key, m, r.path, preset_dir, with_tangents, warnings);
        } catch (const AssetError& e) {
            failed_now_[key] = e.what();
            r.error = e.what();
        }
    }
    return r;
}

const MeshEntry* MeshCache::loadNow(const std::string& key, const MeshSettings& m, const std::string& path,
                                    const std::string& preset_dir, bool tangents, std::vector<std::string>& warnings) {
    const auto start = std::chrono::steady_clock::now();
    LoadProgress progress;
    if (observer_)
        progress.on_change = [&](LoadPhase p, float f) {
            observer_(path.empty() ? m.source : path, p, f,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        };
    LoadedModel model = loadSceneMesh(m, preset_dir, assets_dir_, warnings, tangents, limits_, observer_ ? &progress : nullptr);
    if (memory_ && !path.empty())
        if (std::string refused = memory_->charge(key, model.mesh.bytes()); !refused.empty())
            throw AssetError(path, "its mesh " + refused);
    if (observer_) progress.set(LoadPhase::Upload);
    const auto upload_start = std::chrono::steady_clock::now();
    auto gpu = std::make_shared<GpuMesh>(model.mesh);
    const double upload = std::chrono::duration<double>(std::chrono::steady_clock::now() - upload_start).count();
    MeshEntry& entry = meshes_[key] = makeEntry(m, path, model, std::move(gpu), upload);
    if (observer_) progress.set(LoadPhase::Done, 1.0f);
    return &entry;
}

void MeshCache::endPrepare(std::vector<std::string>& warnings) {
    // Loads no object asks for any more (its source changed again) are dropped.
    for (auto& [key, job] : jobs_)
        if (!wanted_loads_.count(key)) {
            job->abandoned = true;
            job->progress.cancel = true;
        }
    for (std::string& w : load_warnings_) warnings.push_back(std::move(w));
    load_warnings_.clear();
    // What no object uses any more is freed; what several use stays once.
    for (auto it = meshes_.begin(); it != meshes_.end();) it = it->second.mesh.use_count() == 1 ? meshes_.erase(it) : std::next(it);
}

MeshEntry MeshCache::makeEntry(const MeshSettings& m, const std::string& path, LoadedModel& model,
                               std::shared_ptr<GpuMesh> gpu, double upload_seconds,
                               const std::optional<MeshReport>& report) const {
    auto info = std::make_shared<MeshInfo>();
    info->source = m.source;
    info->path = path;
    info->origin = model.origin;
    info->phases = model.phases;
    info->phases.upload = upload_seconds;
    info->fit = model.fit;
    if (report) {
        info->report = *report;
        info->analyzed = true;
    } else if (analyze_) {
        info->report = analyzeMesh(model.mesh);
        info->analyzed = true;
    } else {
        info->report.vertices = model.mesh.vertices.size();
        info->report.triangles = model.mesh.triangleCount();
    }
    for (const MeshPart& part : model.mesh.parts)
        info->materials.push_back(part.material < model.materials.size() ? model.materials[part.material].name : "");
    MeshEntry entry{std::move(gpu), model.tangents, path, nullptr, {}, info, model.mesh.bytes()};
    entry.dependencies = model.dependencies;
    if (!model.materials.empty())
        entry.materials = std::make_shared<const ModelMaterials>(
            ModelMaterials{path, std::move(model.materials), std::move(model.images)});
    return entry;
}

void MeshCache::startLoad(const std::string& key, const MeshSettings& settings, const std::string& path,
                          const std::string& preset_dir, bool tangents) {
    auto& slot = jobs_[key];
    if (slot && !slot->abandoned) return;
    // Asked for again after it was dropped (A, B, A again): that one is cancelled already; it ends on its
    // own, and a fresh load starts.
    if (slot) retired_jobs_.push_back(std::move(slot));
    slot = std::make_unique<LoadJob>();
    LoadJob* job = slot.get();
    job->key = key;
    job->path = path;
    job->preset_dir = preset_dir;
    job->settings = settings;
    job->tangents = tangents;
    job->started = std::chrono::steady_clock::now();
    job->analyze = analyze_;
    job->worker = std::thread([job, limits = limits_, assets = assets_dir_, context = upload_context_,
                               mutex = &upload_mutex_] {
        // Below the GL thread: on a 2-core machine the frames (llvmpipe's threads) come first. The import
        // sandbox's child, forked from here, inherits it.
        ::setpriority(PRIO_PROCESS, pid_t(::syscall(SYS_gettid)), 10);
        try {
            job->model = loadSceneMesh(job->settings, job->preset_dir, assets, job->warnings, job->tangents, limits,
                                       &job->progress);
            // The inspector's walk over the mesh (a second for 2M triangles) is not the GL thread's to wait for.
            if (job->analyze && !job->progress.cancel) {
                job->progress.set(LoadPhase::Inspect);
                job->report = analyzeMesh(job->model->mesh);
            }
            if (context && !job->progress.cancel) {
                std::lock_guard<std::mutex> lock(*mutex);
                context->makeCurrent();
                job->progress.set(LoadPhase::Upload);
                job->buffers = GpuMesh::uploadBuffers(job->model->mesh);
                glFinish();  // complete before the GL thread's context uses them
                context->release();
            }
        } catch (const LoadCancelled&) {
            job->progress.cancel = true;
        } catch (const AssetError& e) {
            job->error = e.what();
        } catch (const std::exception& e) {
            job->error = job->path + ": " + e.what();
        }
        job->finished = true;
    });
}

bool MeshCache::pollLoads() {
    // Per frame: at most this much is written to the GPU (about 10 ms on llvmpipe).
    constexpr size_t kUploadSlice = size_t(16) << 20;
    bool changed = false;
    for (auto it = retired_jobs_.begin(); it != retired_jobs_.end();) {
        if (!(*it)->finished) {
            ++it;
            continue;
        }
        if ((*it)->worker.joinable()) (*it)->worker.join();
        it = retired_jobs_.erase(it);
    }
    for (auto it = jobs_.begin(); it != jobs_.end();) {
        LoadJob& j = *it->second;
        if (!j.finished) {
            ++it;
            continue;
        }
        if (j.worker.joinable()) j.worker.join();
        const bool dropped = j.abandoned || j.progress.cancel;
        if (j.model && !dropped) {
            const auto start = std::chrono::steady_clock::now();
            if (j.buffers) {
                j.gpu = std::make_shared<GpuMesh>(j.model->mesh, std::move(*j.buffers));
                j.buffers.reset();
                j.uploaded = j.gpu->uploadBytes();
            } else {
                if (!j.gpu) {
                    j.progress.set(LoadPhase::Upload, 0.0f);
                    j.gpu = std::make_shared<GpuMesh>(j.model->mesh, GpuMesh::Deferred{});
                }
                j.uploaded = j.gpu->upload(j.model->mesh, j.uploaded, kUploadSlice);
            }
            j.upload_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            j.progress.fraction = float(double(j.uploaded) / double(std::max<size_t>(j.gpu->uploadBytes(), 1)));
            if (j.uploaded < j.gpu->uploadBytes()) {
                ++it;
                continue;
            }
            meshes_[j.key] = makeEntry(j.settings, j.path, *j.model, j.gpu, j.upload_seconds, j.report);
        } else if (!dropped && !j.error.empty()) {
            load_errors_[j.key] = j.error;
        } else if (!j.abandoned) {
            cancelled_.insert(j.key);
        }
        if (!dropped)
            for (const std::string& w : j.warnings) load_warnings_.push_back(w);
        it = jobs_.erase(it);
        changed = true;
    }
    return changed;
}

LoadingStatus MeshCache::loading() const {
    LoadingStatus s;
    for (const auto& [key, job] : jobs_) {
        if (job->abandoned || job->progress.cancel) continue;
        if (s.loads++ == 0) {
            s.active = true;
            s.file = job->path;
            s.phase = job->progress.currentPhase();
            s.fraction = job->progress.fraction;
            s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - job->started).count();
        }
    }
    return s;
}

void MeshCache::cancelLoads() {
    for (auto& [key, job] : jobs_) job->progress.cancel = true;
}

bool MeshCache::reloadChanged(const std::set<std::string>& files) {
    // A failed or cancelled background load is tried again when its file changes.
    for (auto it = load_errors_.begin(); it != load_errors_.end();)
        it = std::any_of(files.begin(), files.end(), [&](const std::string& f) { return it->first.find("|" + f + "|") != std::string::npos; })
                 ? load_errors_.erase(it)
                 : std::next(it);
    bool any = false;
    for (auto it = meshes_.begin(); it != meshes_.end();) {
        const auto& deps = it->second.dependencies;
        const bool dependency = std::any_of(deps.begin(), deps.end(), [&](const std::string& d) { return files.count(d) > 0; });
        if ((!it->second.path.empty() && files.count(it->second.path)) || dependency) {
            it = meshes_.erase(it);
            any = true;
        } else {
            ++it;
        }
    }
    return any;
}

void MeshCache::reloadAll() {
    load_errors_.clear();
    cancelled_.clear();
    meshes_.clear();
}

}  // namespace sp
