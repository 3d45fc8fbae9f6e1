#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "geometry/builtin_meshes.h"
#include "io/mesh_source.h"
#include "io/model_loader.h"
#include "render/offscreen_target.h"
#include "render/raster_state.h"
#include "geometry/transforms.h"

namespace sp {

namespace {
// A program that lights nothing: the ID buffer's (mesh.vert and id.frag) and [debug] normal_lines'
// (mesh.vert, normal_lines.geom and normal_lines.frag), instanced or not.
ProgramVariant plainVariant(ProgramKind kind, bool instanced) {
    ProgramVariant v;
    v.kind = kind;
    v.num_lights = 0;
    v.instanced = instanced;
    return v;
}
ProgramVariant normalLinesVariant(bool instanced) { return plainVariant(ProgramKind::NormalLines, instanced); }
ProgramVariant idVariant(bool instanced) { return plainVariant(ProgramKind::Id, instanced); }

ProgramVariant gizmoVariant() {
    ProgramVariant v;
    v.kind = ProgramKind::Gizmo;
    return v;
}
ProgramVariant skyboxVariant() {
    ProgramVariant v;
    v.kind = ProgramKind::Skybox;
    return v;
}
}  // namespace

std::string attributedWarning(const std::string& warning, const std::string& preset_path) {
    return warning.rfind("warning:", 0) == 0 && !preset_path.empty() ? preset_path + ": " + warning : warning;
}

Renderer::Renderer(ResourcePaths paths, ModelImportLimits model_limits)
    : paths_(std::move(paths)), model_limits_(model_limits), programs_(paths_.shader_dir) {
    max_anisotropy_ = TextureSet().maxAnisotropy();
}

void Renderer::enableProgramTrials(double seconds) {
    trial_seconds_ = seconds;
    programs_.setTrial([this](const CachedProgram& p, const ProgramVariant& v) { return trialDraw(p, v); });
}

const TextureSet* Renderer::textures(size_t object) const {
    return object < objects_.size() ? objects_[object].textures.get() : nullptr;
}

std::optional<std::string> Renderer::trialDraw(const CachedProgram& program, const ProgramVariant& variant) {
    // The ID program writes integers: it cannot draw into the RGBA8 test target, and only pick() uses it.
    if (!trial_scene_ || variant.kind == ProgramKind::Id) return std::nullopt;
    // The first object with a mesh stands in for the scene: nothing to draw with yet otherwise.
    size_t index = 0;
    while (index < objects_.size() && (!objects_[index].mesh || index >= trial_scene_->objects.size())) ++index;
    if (index == objects_.size()) return std::nullopt;
    const ObjectGpu& og = objects_[index];
    // Both bindings: the caller may be reading from one framebuffer while drawing into another (pick()).
    GLint previous_fbo = 0, previous_read_fbo = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous_read_fbo);
    glGetIntegerv(GL_VIEWPORT, viewport);
    if (!trial_target_) trial_target_ = std::make_unique<OffscreenTarget>(64, 64, 0);
    trial_target_->bind();
    glViewport(0, 0, 64, 64);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    og.textures->bind(trial_scene_->objects[index].texture);
    skybox_.bind();
    glUseProgram(program.id());
    setUniforms(program, *trial_scene_, trial_scene_->objects[index], FrameInput{64, 64, 0.0, 0});
    og.mesh->drawTriangles();
    glUseProgram(0);
    glBindVertexArray(0);
    og.textures->unbind();
    skybox_.unbind();
    // The fence is passed when the GPU (llvmpipe's threads) has finished the draw.
    GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    const GLuint64 timeout_ns = GLuint64(trial_seconds_ * 1e9);
    const auto start = std::chrono::steady_clock::now();
    const GLenum waited = glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, timeout_ns);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    glDeleteSync(fence);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous_fbo));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previous_read_fbo));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    // A driver with robustness (GL 4.5 or KHR_robustness) says when its watchdog reset the GPU.
    if ((epoxy_gl_version() >= 45 || epoxy_has_gl_extension("GL_KHR_robustness")) &&
        glGetGraphicsResetStatus() != GL_NO_ERROR)
        return std::string("the GPU driver reset the context while this program drew a test frame "
                           "(a shader may loop forever); restart the playground");
    if (waited == GL_TIMEOUT_EXPIRED || waited == GL_WAIT_FAILED) {
        std::ostringstream s;
        s << "program rejected: it did not finish drawing a 64x64 test frame in " << trial_seconds_
          << " s (a shader may loop forever); drawing with the last good program";
        return s.str();
    }
    // A frame's cost grows with its pixels: project the test frame's time to the window's frame.
    return slowTrialRejection(took, trial_seconds_,
                              last_frame_pixels_ > 0.0
                                  ? last_frame_pixels_
                                  : double(trial_scene_->output.width) * double(trial_scene_->output.height));
}

std::optional<std::string> slowTrialRejection(double took, double limit, double frame_pixels) {
    // Only a test frame that took a tenth of the limit is projected, so that a scheduling hiccup of a
    // few milliseconds on a loaded machine never rejects an ordinary program (about 1 ms a test frame).
    const double projected = took * frame_pixels / (64.0 * 64.0);
    if (took < 0.1 * limit || projected <= 10.0 * limit) return std::nullopt;
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(2);
    s << "program rejected: a 64x64 test frame took " << took << " s, so a frame of " << std::lround(frame_pixels)
      << " pixels would take about " << std::lround(projected) << " s (a shader may loop forever); "
      << "drawing with the last good program";
    return s.str();
}

ProgramVariant Renderer::unlitVariant(const Scene& scene) const {
    // Light markers and the selection outline: C = C_o, no fog, no debug view.
    SceneObject plain;
    Scene bare;
    bare.lights = scene.lights;
    ProgramVariant v = variantFor(bare, plain, "");
    v.kind = ProgramKind::Unlit;
    return v;
}

PrepareReport Renderer::prepare(const Scene& scene, const std::string& preset_dir) {
    PrepareReport report;
    if (trial_seconds_ > 0.0) trial_scene_ = scene;
    skybox_.prepare(scene.skybox, preset_dir, paths_.assets_dir, report.asset_errors);
    objects_.resize(scene.objects.size());
    std::map<std::string, std::string> failed_meshes;  // this call's load errors, once per mesh
    std::set<std::string> wanted_loads;                // background loads an object asks for
    std::set<std::string> asked;                       // variants whose errors are reported already
    auto program = [&](const ProgramVariant& v) {
        const bool first = asked.insert(v.key()).second;
        return programs_.get(v, first ? &report.shader_errors : nullptr);
    };
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& obj = scene.objects[i];
        ObjectGpu& og = objects_[i];
        const std::string prefix = objectKeyPrefix(scene, i);
        if (!og.textures) og.textures = std::make_unique<TextureSet>();
        og.textures->prepare(obj.texture, scene.debug.view, preset_dir, paths_.assets_dir, prefix, texture_cache_,
                             report.asset_errors, report.warnings);
        const TextureSet& ts = *og.textures;
        BoundTextures bound{ts.slot(TextureRole::Diffuse) != nullptr, ts.slot(TextureRole::Normal) != nullptr,
                            ts.slot(TextureRole::Height) != nullptr, ts.slot(TextureRole::Specular) != nullptr,
                            skybox_.ready()};
        const ProgramVariant variant = variantFor(scene, obj, preset_dir, bound);
        const ShadingSettings shading = effectiveShading(scene, obj);
        if (obj.normal_map.enabled && !bound.normal)
            report.warnings.push_back("warning: " + prefix + "normal_map.enabled = true, but " + prefix +
                                      "texture.normal is empty: no normal map to apply");
        if (obj.parallax.mode != ParallaxMode::Off && !bound.height)
            report.warnings.push_back("warning: " + prefix + "parallax.mode = \"" + toString(obj.parallax.mode) +
                                      "\", but " + prefix + "texture.height is empty: parallax needs a height map");
        // What the object asks for and has the maps for, but the shading model's variant leaves out.
        if ((obj.normal_map.enabled && bound.normal && !variant.normal_mapping) ||
            (obj.parallax.mode != ParallaxMode::Off && bound.height && variant.parallax == ParallaxMode::Off))
            report.warnings.push_back("warning: " + prefix + "normal mapping and parallax work per fragment; shading.model = \"" +
                                      toString(shading.model) + "\" lights per " +
                                      (shading.model == ShadingModel::Flat ? "triangle" : "vertex") +
                                      " and ignores them (use \"phong\")");

        const MeshSettings& m = obj.mesh;
        const std::string path = resolveMeshPath(m.source, preset_dir, paths_.assets_dir);
        const std::string key = m.source + "|" + path + "|" + std::to_string(isBuiltinMesh(m.source) ? m.resolution : 0) +
                                "|" + (effectiveFit(m) ? "fit" : "") + "|" + toString(m.normals) + "|" +
                                (m.weld ? "weld" : "");
        const bool tangents = variant.readsTangents();
        // With tangents when any object of this mesh reads them: one upload serves all.
        auto found = meshes_.find(key);
        const bool with_tangents = tangents || (found != meshes_.end() && found->second.tangents);
        auto attach = [&](const MeshEntry& e) {
            og.mesh = e.mesh;
            og.mesh_settings = m;
            og.mesh_path = e.path;
            og.materials = e.materials;
            og.info = e.info;
            og.mesh_dependencies = e.dependencies;
        };
        if (found != meshes_.end() && (found->second.tangents || !tangents)) {
            attach(found->second);
        } else if (auto failed = failed_meshes.find(key); failed != failed_meshes.end()) {
            report.asset_errors.push_back({prefix + "mesh.source", failed->second});
        } else if (async_loads_ && !path.empty()) {
            // A model file loads in the background; the object draws its last mesh meanwhile.
            wanted_loads.insert(key);
            if (auto e = load_errors_.find(key); e != load_errors_.end()) {
                report.asset_errors.push_back({prefix + "mesh.source", e->second});
            } else if (cancelled_.count(key)) {
                report.warnings.push_back("warning: " + prefix + "mesh.source: loading " + path +
                                          " was cancelled; F5 (reload all) loads it again");
            } else {
                startLoad(key, m, path, preset_dir, with_tangents);
                report.loading = true;
            }
        } else {
            try {
                const auto start = std::chrono::steady_clock::now();
                LoadProgress progress;
                if (load_observer_)
                    progress.on_change = [&](LoadPhase p, float f) {
                        load_observer_(path.empty() ? m.source : path, p, f,
                                       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
                    };
                LoadedModel model = loadSceneMesh(m, preset_dir, paths_.assets_dir, report.warnings, with_tangents,
                                                  model_limits_, load_observer_ ? &progress : nullptr);
                if (load_observer_) progress.set(LoadPhase::Upload);
                const auto upload_start = std::chrono::steady_clock::now();
                auto gpu = std::make_shared<GpuMesh>(model.mesh);
                const double upload = std::chrono::duration<double>(std::chrono::steady_clock::now() - upload_start).count();
                meshes_[key] = makeEntry(m, path, model, std::move(gpu), upload);
                if (load_observer_) progress.set(LoadPhase::Done, 1.0f);
                attach(meshes_[key]);
            } catch (const AssetError& e) {
                failed_meshes[key] = e.what();
                report.asset_errors.push_back({prefix + "mesh.source", e.what()});
            }
        }
        if (program(variant)) {
            og.variant = variant;
            og.program_key = variant.key();
        }
        prepareParts(scene, i, preset_dir, report, program);
        if (og.mesh && og.mesh->hasLinesOrPoints() && og.variant) {
            ProgramVariant unlit = *og.variant;
            unlit.kind = ProgramKind::Unlit;
            program(unlit);
            og.unlit_key = unlit.key();
        }
    }
    // Loads no object asks for any more (its source changed again) are dropped.
    for (auto& [key, job] : jobs_)
        if (!wanted_loads.count(key)) {
            job->abandoned = true;
            job->progress.cancel = true;
        }
    for (std::string& w : load_warnings_) report.warnings.push_back(std::move(w));
    load_warnings_.clear();
    report.loading |= loading().active;
    // What no object uses any more is freed; what several use stays once.
    for (auto it = meshes_.begin(); it != meshes_.end();) it = it->second.mesh.use_count() == 1 ? meshes_.erase(it) : std::next(it);
    texture_cache_.prune();
    if (skybox_.ready()) program(skyboxVariant());
    if (scene.debug.axes || scene.debug.light_lines || scene.debug.observer) program(gizmoVariant());
    if (scene.debug.normal_lines > 0.0f)
        for (const SceneObject& o : scene.objects) program(normalLinesVariant(o.instances.total() > 1));
    // The light markers' program (the selection outline's is built at its first draw: the window's alone).
    if (scene.debug.show_lights) {
        program(unlitVariant(scene));
        if (!marker_mesh_)
            if (auto sphere = makeBuiltinMesh("sphere", 12)) marker_mesh_ = std::make_unique<GpuMesh>(*sphere);
    }
    return report;
}

Renderer::MeshEntry Renderer::makeEntry(const MeshSettings& m, const std::string& path, LoadedModel& model,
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
    } else if (analyze_meshes_) {
        info->report = analyzeMesh(model.mesh);
        info->analyzed = true;
    } else {
        info->report.vertices = model.mesh.vertices.size();
        info->report.triangles = model.mesh.triangleCount();
    }
    for (const MeshPart& part : model.mesh.parts)
        info->materials.push_back(part.material < model.materials.size() ? model.materials[part.material].name : "");
    MeshEntry entry{std::move(gpu), model.tangents, path, nullptr, {}, info};
    entry.dependencies = model.dependencies;
    if (!model.materials.empty())
        entry.materials = std::make_shared<const ModelMaterials>(
            ModelMaterials{path, std::move(model.materials), std::move(model.images)});
    return entry;
}

void Renderer::startLoad(const std::string& key, const MeshSettings& settings, const std::string& path,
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
    job->analyze = analyze_meshes_;
    job->worker = std::thread([job, limits = model_limits_, assets = paths_.assets_dir, context = upload_context_,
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

bool Renderer::pollLoads() {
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

LoadingStatus Renderer::loading() const {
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

void Renderer::cancelLoads() {
    for (auto& [key, job] : jobs_) job->progress.cancel = true;
}

std::optional<MeshSettings> Renderer::drawnMesh(size_t object) const {
    return object < objects_.size() && objects_[object].mesh ? objects_[object].mesh_settings : std::nullopt;
}

Renderer::~Renderer() {
    for (auto& [key, job] : jobs_) job->progress.cancel = true;
    for (auto& job : retired_jobs_) job->progress.cancel = true;
    for (auto& [key, job] : jobs_)
        if (job->worker.joinable()) job->worker.join();
    for (auto& job : retired_jobs_)
        if (job->worker.joinable()) job->worker.join();
}

template <class ProgramFor>
void Renderer::prepareParts(const Scene& scene, size_t i, const std::string& preset_dir, PrepareReport& report,
                            ProgramFor&& program) {
    const SceneObject& obj = scene.objects[i];
    ObjectGpu& og = objects_[i];
    if (!og.mesh || !og.materials || og.mesh->parts().empty()) {
        og.parts.clear();
        return;
    }
    const ModelMaterials& mm = *og.materials;
    const std::vector<MeshPart>& ranges = og.mesh->parts();
    if (og.parts.size() != ranges.size()) og.parts.resize(ranges.size());
    const std::string prefix = objectKeyPrefix(scene, i);
    const EmbeddedTextures embedded{mm.path, &mm.images};
    for (size_t p = 0; p < ranges.size(); ++p) {
        PartGpu& part = og.parts[p];
        part.range = ranges[p];
        const FileMaterial& fm = ranges[p].material < mm.materials.size() ? mm.materials[ranges[p].material] : FileMaterial{};
        part.material = fm.name;
        part.surface = fileSurface(obj, fm);
        if (!part.textures) part.textures = std::make_unique<TextureSet>();
        std::vector<AssetProblem> errors;
        part.textures->prepare(part.surface.texture, scene.debug.view, preset_dir, paths_.assets_dir, prefix,
                               texture_cache_, errors, report.warnings, &embedded);
        // A texture the file names and cannot be read is the checker and a warning (naming the file and the
        // material); one the preset names stays the preset's error.
        for (AssetProblem& e : errors) {
            const std::string slot = e.key.substr(prefix.size());
            if (obj.presetSets(slot)) report.asset_errors.push_back(std::move(e));
            else
                report.warnings.push_back(mm.path + ": warning: material '" + fm.name + "': " + slot + ": " +
                                          e.message + "; drawing the checker pattern");
        }
        const TextureSet& ts = *part.textures;
        BoundTextures bound{ts.slot(TextureRole::Diffuse) != nullptr, ts.slot(TextureRole::Normal) != nullptr,
                            ts.slot(TextureRole::Height) != nullptr, ts.slot(TextureRole::Specular) != nullptr,
                            skybox_.ready()};
        SceneObject drawn = obj;
        drawn.material = part.surface.material;
        drawn.texture = part.surface.texture;
        drawn.normal_map = part.surface.normal_map;
        const ProgramVariant variant = variantFor(scene, drawn, preset_dir, bound);
        if (program(variant)) {
            part.variant = variant;
            part.program_key = variant.key();
        }
    }
}

void Renderer::setUniforms(const CachedProgram& p, const Scene& scene, const SceneObject& object,
                           const FrameInput& frame, const Surface* surface) const {
    // Every uniform of the renderer's table (render/uniform_table.h) that the program uses.
    setDrawUniforms(p.locations(), uniformInputs(scene, object, frame.width, frame.height, frame.time_seconds, surface));

    // A custom program's own uniforms: the scene's [uniforms] value, else the annotation's default.
    for (const CustomUniform& u : p.custom_uniforms) {
        float v[4] = {0, 0, 0, 0};
        auto it = scene.uniforms.find(u.name);
        for (int i = 0; i < u.components; ++i)
            v[i] = it != scene.uniforms.end() && size_t(i) < it->second.values.size() ? float(it->second.values[size_t(i)])
                                                                                     : u.defaults[size_t(i)];
        switch (u.type) {
            case GL_FLOAT: glUniform1f(u.location, v[0]); break;
            case GL_FLOAT_VEC2: glUniform2fv(u.location, 1, v); break;
            case GL_FLOAT_VEC3: glUniform3fv(u.location, 1, v); break;
            case GL_FLOAT_VEC4: glUniform4fv(u.location, 1, v); break;
            case GL_INT: glUniform1i(u.location, int(std::lround(v[0]))); break;
            case GL_BOOL: glUniform1i(u.location, v[0] != 0.0f ? 1 : 0); break;
            default: break;
        }
    }
}


void Renderer::drawObject(const Scene& scene, size_t i, const FrameInput& frame, const CachedProgram& program,
                          const DrawHooks* hooks) {
    const SceneObject& obj = scene.objects[i];
    ObjectGpu& og = objects_[i];
    const int copies = obj.instances.total();
    applyRasterState(effectiveShading(scene, obj), effectiveDepth(scene, obj));
    // The program of a part, as the hooks choose it from the frame's.
    auto choose = [&](const CachedProgram& frame_program, const ProgramVariant& variant) -> const CachedProgram* {
        return hooks && hooks->program ? hooks->program(frame_program, variant) : &frame_program;
    };
    if (og.parts.empty()) {
        og.textures->bind(obj.texture);
        if (const CachedProgram* p = choose(program, *og.variant)) {
            glUseProgram(p->id());
            setUniforms(*p, scene, obj, frame);
            if (hooks && hooks->uniforms) hooks->uniforms(*p, -1);
            og.mesh->drawTriangles(copies);
            ++draw_calls_;
        }
    }
    // A model with its file's materials: one draw per material, each with its textures and program.
    for (size_t k = 0; k < og.parts.size(); ++k) {
        const PartGpu& part = og.parts[k];
        const CachedProgram* own = part.variant ? programs_.find(part.program_key) : nullptr;
        // Its program failed: the object's keeps it drawn.
        const CachedProgram* p = choose(own ? *own : program, own ? *part.variant : *og.variant);
        if (!p) continue;
        part.textures->bind(part.surface.texture);
        glUseProgram(p->id());
        setUniforms(*p, scene, obj, frame, &part.surface);
        if (hooks && hooks->uniforms) hooks->uniforms(*p, int(k));
        og.mesh->drawTriangleRange(part.range.first, part.range.count, copies);
        ++draw_calls_;
    }
    if (!og.parts.empty()) og.textures->bind(obj.texture);
    if (og.mesh->hasLinesOrPoints() && (!hooks || hooks->lines_and_points)) {
        if (const CachedProgram* u = programs_.find(og.unlit_key)) {
            glUseProgram(u->id());
            setUniforms(*u, scene, obj, frame);
            glPointSize(4.0f);
            og.mesh->drawLines(copies);
            og.mesh->drawPoints(copies);
            draw_calls_ += 2;
        }
    }
}

void Renderer::draw(const Scene& scene, const FrameInput& frame) {
    last_frame_pixels_ = double(frame.width) * double(frame.height);
    glViewport(frame.origin_x, frame.origin_y, frame.width, frame.height);
    const Vec3& bg = scene.background.color;
    glClearColor(bg[0], bg[1], bg[2], 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    // Only the frame's own pixels: beside a docked panel column the rest is the panels'. A caller's
    // scissor (a split view's half) already limits it.
    const bool scissored = glIsEnabled(GL_SCISSOR_TEST);
    if (!scissored) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(frame.origin_x, frame.origin_y, frame.width, frame.height);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!scissored) glDisable(GL_SCISSOR_TEST);
    draw_calls_ = 0;

    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    if (skybox_.ready()) {
        if (const CachedProgram* sky = programs_.get(skyboxVariant())) {
            // The sky is directions, not places: a perspective view of them even for an orthographic camera.
            CameraSettings cam = scene.camera;
            cam.projection = Projection::Perspective;
            skybox_.draw(*sky, viewMatrix(scene.camera), projectionMatrix(cam, aspect));
        }
    }
    skybox_.bind();  // environment reflection reads it too
    for (size_t i = 0; i < scene.objects.size() && i < objects_.size(); ++i) {
        const ObjectGpu& og = objects_[i];
        if (!scene.objects[i].visible || !og.mesh || !og.variant) continue;
        // The last good variant: after a failed rebuild the object may ask for a
        // program that does not exist, and we keep drawing with the old one.
        if (const CachedProgram* program = programs_.find(og.program_key)) {
            drawObject(scene, i, frame, *program);
            og.textures->unbind();
        }
    }
    restoreRasterState();
    skybox_.unbind();
    if (scene.debug.normal_lines > 0.0f) drawNormalLines(scene, frame);
    if (scene.debug.show_lights) drawLightMarkers(scene, frame, nullptr);
    drawGizmos(scene, frame);
    if (frame.selected_object >= 0 && size_t(frame.selected_object) < scene.objects.size())
        drawOutline(scene, size_t(frame.selected_object), frame);
    restoreRasterState();
    if (scene.debug.observer && !in_observer_) drawObserver(scene, frame);
}

void Renderer::drawGizmos(const Scene& scene, const FrameInput& frame) {
    if (!scene.debug.axes && !scene.debug.light_lines) return;
    const CachedProgram* p = programs_.get(gizmoVariant());
    if (!p) return;
    std::vector<GizmoLine> lines;
    if (scene.debug.axes) lines = axisLines();
    if (scene.debug.light_lines) {
        const std::vector<GizmoLine> l = lightLines(scene, frame.selected_object >= 0 ? frame.selected_object : 0);
        lines.insert(lines.end(), l.begin(), l.end());
    }
    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    gizmos_.draw(*p, lines, projectionMatrix(scene.camera, aspect) * viewMatrix(scene.camera));
    restoreRasterState();
}

void Renderer::drawObserver(const Scene& scene, const FrameInput& frame) {
    const CachedProgram* p = programs_.get(gizmoVariant());
    if (!p) return;
    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    const InsetRect r = observerInset(frame.origin_x, frame.origin_y, frame.width, frame.height);
    // Within the caller's scissor (a split view's half), if it has one.
    GLboolean had_scissor = glIsEnabled(GL_SCISSOR_TEST);
    GLint box[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_SCISSOR_BOX, box);
    auto clip = [&](int x, int y, int w, int h) {
        int x0 = x, y0 = y, x1 = x + w, y1 = y + h;
        if (had_scissor) {
            x0 = std::max(x0, box[0]);
            y0 = std::max(y0, box[1]);
            x1 = std::min(x1, box[0] + box[2]);
            y1 = std::min(y1, box[1] + box[3]);
        }
        glScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
    };
    glEnable(GL_SCISSOR_TEST);
    // A 2-pixel light frame, then the inset drawn as a frame of its own.
    clip(r.x - 2, r.y - 2, r.width + 4, r.height + 4);
    glClearColor(0.85f, 0.85f, 0.85f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    clip(r.x, r.y, r.width, r.height);
    Scene observed = scene;
    observed.camera = observerCamera(scene.camera, aspect);
    FrameInput inset = frame;
    inset.origin_x = r.x;
    inset.origin_y = r.y;
    inset.width = r.width;
    inset.height = r.height;
    inset.selected_object = -1;
    in_observer_ = true;
    const auto calls = draw_calls_;
    draw(observed, inset);
    draw_calls_ += calls;
    in_observer_ = false;
    const float inset_aspect = float(r.width) / float(std::max(r.height, 1));
    glViewport(r.x, r.y, r.width, r.height);
    gizmos_.draw(*p, frustumLines(scene.camera, aspect),
                 projectionMatrix(observed.camera, inset_aspect) * viewMatrix(observed.camera));
    restoreRasterState();
    glViewport(frame.origin_x, frame.origin_y, frame.width, frame.height);
    if (had_scissor) glScissor(box[0], box[1], box[2], box[3]);
    else glDisable(GL_SCISSOR_TEST);
}

void Renderer::drawLightMarkers(const Scene& scene, const FrameInput& frame, const CachedProgram* id_program) {
    const CachedProgram* unlit = id_program ? id_program : programs_.get(unlitVariant(scene));
    if (!marker_mesh_ || !unlit) return;
    applyRasterState(ShadingSettings{}, DepthSettings{});
    glUseProgram(unlit->id());
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const Light& light = scene.lights[l];
        // A sphere whose radius grows with its distance from the eye: about the same size on screen.
        const float d = glm::distance(toGlm(light.position), toGlm(scene.camera.position));
        SceneObject marker;
        marker.transform.translate = light.position;
        const float r = std::max(0.02f * d, 1e-4f);
        marker.transform.scale = {r, r, r};
        // Its colour, brought into [0, 1] by its largest channel; a disabled light is dark grey.
        const float peak = std::max({light.color[0], light.color[1], light.color[2], 1.0f});
        marker.material.color = light.enabled ? Vec3{light.color[0] / peak, light.color[1] / peak, light.color[2] / peak}
                                              : Vec3{0.25f, 0.25f, 0.25f};
        setUniforms(*unlit, scene, marker, frame);
        if (id_program) glUniform1ui(unlit->location(UniformId::PickId), GLuint(0x10000 + l + 1));
        marker_mesh_->drawTriangles();
    }
}

namespace {
// The stencil bits of the bound draw framebuffer (the window's or an offscreen target's).
int stencilBits() {
    GLint fbo = 0, bits = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    GLint type = GL_NONE;
    const GLenum attachment = fbo ? GL_STENCIL_ATTACHMENT : GL_STENCIL;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_NONE) return 0;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &bits);
    return bits;
}
}  // namespace

void Renderer::drawOutline(const Scene& scene, size_t i, const FrameInput& frame) {
    const ObjectGpu& og = objects_[i];
    const CachedProgram* unlit = programs_.get(unlitVariant(scene));
    if (!og.mesh || !unlit || !scene.objects[i].visible) return;
    // The selection's silhouette in orange, 2 pixels wide, over what hides it: the object marks the
    // stencil buffer, then is drawn shifted by 2 pixels in 8 directions where it left no mark.
    SceneObject shown = scene.objects[i];
    shown.material.color = {1.0f, 0.55f, 0.1f};
    shown.material.use_vertex_color = false;
    const int copies = shown.instances.total();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(unlit->id());
    setUniforms(*unlit, scene, shown, frame);
    if (stencilBits() == 0) {
        // No stencil buffer to mask with: the object's edges instead.
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        og.mesh->drawTriangles(copies);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        return;
    }
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    og.mesh->drawTriangles(copies);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    const glm::mat4 projection = projectionMatrix(scene.camera, aspect);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            if (!dx && !dy) continue;
            // A shift of 2 pixels in normalized device coordinates: x' = x + t w in clip space.
            const glm::vec3 t(4.0f * float(dx) / float(frame.width), 4.0f * float(dy) / float(frame.height), 0.0f);
            const glm::mat4 shifted = glm::translate(glm::mat4(1.0f), t) * projection;
            glUniformMatrix4fv(unlit->location(UniformId::Projection), 1, GL_FALSE, glm::value_ptr(shifted));
            og.mesh->drawTriangles(copies);
        }
    glDisable(GL_STENCIL_TEST);
    glDepthMask(GL_TRUE);
}

void Renderer::drawNormalLines(const Scene& scene, const FrameInput& frame) {
    applyRasterState(ShadingSettings{}, DepthSettings{});
    for (size_t i = 0; i < scene.objects.size() && i < objects_.size(); ++i) {
        const SceneObject& obj = scene.objects[i];
        const ObjectGpu& og = objects_[i];
        if (!obj.visible || !og.mesh) continue;
        const CachedProgram* p = programs_.get(normalLinesVariant(obj.instances.total() > 1));
        if (!p) continue;
        glUseProgram(p->id());
        setUniforms(*p, scene, obj, frame);
        glUniform1f(p->location(UniformId::NormalLineLength), scene.debug.normal_lines);
        og.mesh->drawVertices(obj.instances.total());
        ++draw_calls_;
    }
}


PickResult Renderer::pick(const Scene& scene, const FrameInput& frame, int x, int y) {
    PickResult result;
    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return result;
    // First: making GL objects binds them to create them (gl_objects.cpp), which unbinds the caller's.
    GLint previous_fbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
    // An R32UI colour buffer and a depth buffer the size of the frame; only the clicked pixel is drawn (scissor).
    gl::Framebuffer fbo = gl::makeFramebuffer("pick");
    gl::Renderbuffer ids = gl::makeRenderbuffer("pick ids"), depth = gl::makeRenderbuffer("pick depth");
    glBindRenderbuffer(GL_RENDERBUFFER, ids.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R32UI, frame.width, frame.height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, frame.width, frame.height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ids.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
    glViewport(0, 0, frame.width, frame.height);
    // Whatever the caller left (the UI's blending, say), IDs are written as they are.
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, 1, 1);
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, zero);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    for (size_t i = 0; i < scene.objects.size() && i < objects_.size(); ++i) {
        const SceneObject& obj = scene.objects[i];
        const ObjectGpu& og = objects_[i];
        if (!obj.visible || !og.mesh) continue;
        const CachedProgram* p = programs_.get(idVariant(obj.instances.total() > 1));
        if (!p) continue;
        ShadingSettings shading = effectiveShading(scene, obj);
        shading.wireframe = false;  // a click on a wireframe object's inside still picks it
        applyRasterState(shading, effectiveDepth(scene, obj));
        glUseProgram(p->id());
        setUniforms(*p, scene, obj, frame);
        glUniform1ui(p->location(UniformId::PickId), GLuint(i + 1));
        og.mesh->drawTriangles(obj.instances.total());
    }
    if (scene.debug.show_lights)
        if (const CachedProgram* p = programs_.get(idVariant(false))) drawLightMarkers(scene, frame, p);
    restoreRasterState();
    GLuint id = 0;
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(x, y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &id);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous_fbo));
    if (id > 0x10000) result.light = int(id - 0x10001);
    else if (id > 0) result.object = int(id - 1);
    return result;
}

bool Renderer::reloadChanged(const std::set<std::string>& files) {
    // A failed or cancelled background load is tried again when its file changes.
    for (auto it = load_errors_.begin(); it != load_errors_.end();)
        it = std::any_of(files.begin(), files.end(), [&](const std::string& f) { return it->first.find("|" + f + "|") != std::string::npos; })
                 ? load_errors_.erase(it)
                 : std::next(it);
    bool any = programs_.rebuildUsing(files) > 0;
    any |= texture_cache_.forget(files);
    any |= skybox_.reloadChanged(files);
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

void Renderer::reloadAll() {
    load_errors_.clear();
    cancelled_.clear();
    programs_.rebuildAll();
    texture_cache_.forgetAll();
    skybox_.reloadAll();
    meshes_.clear();
}

std::set<std::string> Renderer::watchedFiles() const {
    std::set<std::string> files = programs_.files();
    for (const ObjectGpu& og : objects_) {
        if (og.textures)
            for (const std::string& f : og.textures->files()) files.insert(f);
        for (const PartGpu& part : og.parts)
            if (part.textures)
                for (const std::string& f : part.textures->files()) files.insert(f);
        if (!og.mesh_path.empty()) files.insert(og.mesh_path);
        for (const std::string& d : og.mesh_dependencies) files.insert(d);
    }
    for (const std::string& f : skybox_.files()) files.insert(f);
    return files;
}

bool Renderer::animated() {
    for (const ObjectGpu& og : objects_) {
        if (!og.variant) continue;
        const CachedProgram* p = programs_.find(og.program_key);
        if (p && p->location(UniformId::Time) >= 0) return true;
    }
    return false;
}

std::vector<CustomUniform> Renderer::customUniforms() {
    std::vector<CustomUniform> out;
    std::set<std::string> seen;
    for (const ObjectGpu& og : objects_) {
        if (!og.variant || og.variant->kind != ProgramKind::Custom) continue;
        if (const CachedProgram* p = programs_.find(og.program_key))
            for (const CustomUniform& u : p->custom_uniforms)
                if (seen.insert(u.name).second) out.push_back(u);
    }
    return out;
}

std::shared_ptr<const MeshInfo> Renderer::meshInfo(size_t object) const {
    return object < objects_.size() ? objects_[object].info : nullptr;
}

RenderStats Renderer::stats(size_t object) const {
    RenderStats s;
    if (object >= objects_.size()) return s;
    const ObjectGpu& og = objects_[object];
    if (og.mesh) {
        s.triangles = og.mesh->triangleCount();
        s.vertices = og.mesh->vertexCount();
    }
    if (og.variant) s.program = og.variant->name();
    return s;
}

}  // namespace sp
