#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>


#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/program_name.h"
#include "io/mesh_source.h"
#include "io/model_loader.h"
#include "render/object_uniforms.h"
#include "render/offscreen_target.h"
#include "render/pass_variants.h"
#include "render/raster_state.h"
#include "geometry/transforms.h"

namespace sp {


std::string attributedWarning(const std::string& warning, const std::string& preset_path) {
    return warning.rfind("warning:", 0) == 0 && !preset_path.empty() ? preset_path + ": " + warning : warning;
}

Renderer::Renderer(ResourcePaths paths, ModelImportLimits model_limits)
    : paths_(std::move(paths)),
      model_limits_(model_limits),
      programs_(paths_.shader_dir),
      mesh_cache_(paths_.assets_dir, model_limits_) {
    memory_.setLimit(model_limits_.scene_memory_bytes);
    mesh_cache_.setMemory(&memory_);
    max_anisotropy_ = TextureSet().maxAnisotropy();
    programs_.setPresetIncludes(paths_.preset_includes);
}

void Renderer::enableProgramTrials(double seconds, TrialWorker::ContextFactory context, std::function<void()> wake) {
    trial_.enable(seconds);
    if (context) worker_ = std::make_unique<TrialWorker>(std::move(context), seconds, std::move(wake));
    programs_.setTrial([this](const ProgramCache::TrialInput& in) { return startTrial(in); });
}

bool Renderer::settleProgramTrials() {
    const int settled = std::exchange(settled_in_draw_, 0) + (worker_ ? programs_.settleTrials(worker_->take()) : 0);
    return settled > 0;
}

bool Renderer::programTrialsPending() const { return programs_.trialsPending(); }

const TextureSet* Renderer::textures(size_t object) const {
    return object < objects_.size() ? objects_[object].textures.get() : nullptr;
}

// A program tried on the worker's context draws while nothing waits for it; a variant's first program
// (nothing to draw with meanwhile) is waited for, at most the limit and a margin. Without a worker
// (its context could not be made) the test frame is drawn here (trialDraw).
ProgramCache::TrialStart Renderer::startTrial(const ProgramCache::TrialInput& in) {
    using Start = ProgramCache::TrialStart;
    const Scene* scene = trial_.scene();
    // The ID program writes integers: it cannot draw into the RGBA8 test target, and only pick() uses it.
    if (!scene || in.variant.kind == ProgramKind::Id) return {};
    std::string why;
    if (!worker_ || !worker_->usable(&why)) {
        if (worker_) {
            std::cerr << programPrefix() << "the shader watchdog's own GL context failed (" << why
                      << "); new programs are tried in the window's context\n";
            worker_.reset();
        }
        std::optional<std::string> rejected = trialDraw(in.program, in.variant);
        return rejected ? Start{Start::Rejected, *rejected, 0} : Start{};
    }
    if (scene->objects.empty()) return {};
    const double pixels = trial_.framePixels() > 0.0 ? trial_.framePixels()
                                                     : double(scene->output.width) * double(scene->output.height);
    TrialRequest request{++trial_ids_, in.variant.key(), in.stages, in.variant.name(), in.text,
                         in.variant.kind == ProgramKind::Custom, *scene, 0, pixels};
    const uint64_t id = request.id;
    worker_->submit(std::move(request));
    if (!in.has_last_good) {
        if (std::optional<TrialVerdict> v = worker_->wait(id, trial_.seconds() + 1.0))
            return v->rejection ? Start{Start::Rejected, *v->rejection, 0} : Start{};
    }
    fresh_trials_ = true;
    return {Start::Pending, {}, id};
}

std::optional<std::string> Renderer::trialDraw(const CachedProgram& program, const ProgramVariant& variant) {
    const Scene* scene = trial_.scene();
    // The ID program writes integers: it cannot draw into the RGBA8 test target, and only pick() uses it.
    if (!scene || variant.kind == ProgramKind::Id) return std::nullopt;
    // The first object with a mesh stands in for the scene: nothing to draw with yet otherwise.
    size_t index = 0;
    while (index < objects_.size() && (!objects_[index].mesh || index >= scene->objects.size())) ++index;
    if (index == objects_.size()) return std::nullopt;
    const ObjectGpu& og = objects_[index];
    return trial_.run([&] {
        og.textures->bind(scene->objects[index].texture);
        skybox_.bind();
        glUseProgram(program.id());
        setObjectUniforms(program, *scene, scene->objects[index], FrameInput{ProgramTrial::kSize, ProgramTrial::kSize, 0.0, 0});
        og.mesh->drawTriangles();
        glUseProgram(0);
        glBindVertexArray(0);
        og.textures->unbind();
        skybox_.unbind();
    });
}

PrepareReport Renderer::prepare(const Scene& scene, const std::string& preset_dir) {
    PrepareReport report;
    if (trial_.enabled()) trial_.setScene(scene);
    memory_.begin();
    skybox_.prepare(scene.skybox, preset_dir, paths_.assets_dir, memory_, report.asset_errors);
    objects_.resize(scene.objects.size());
    std::set<std::string> asked;  // variants whose errors are reported already
    auto program = [&](const ProgramVariant& v) {
        const bool first = asked.insert(v.key()).second;
        return programs_.get(v, first ? &report.shader_errors : nullptr);
    };
    mesh_cache_.beginPrepare();
    for (size_t i = 0; i < scene.objects.size(); ++i) prepareObject(scene, i, preset_dir, report, program);
    mesh_cache_.endPrepare(report.warnings);
    report.loading |= loading().active;
    texture_cache_.prune();
    if (skybox_.ready()) program(skyboxVariant());
    overlays_.prepare(scene, program);
    return report;
}

template <class ProgramFor>
void Renderer::prepareObject(const Scene& scene, size_t i, const std::string& preset_dir, PrepareReport& report,
                             ProgramFor&& program) {
    const SceneObject& obj = scene.objects[i];
    ObjectGpu& og = objects_[i];
    const std::string prefix = objectKeyPrefix(scene, i);
    if (!og.textures) og.textures = std::make_unique<TextureSet>();
    og.textures->prepare(obj.texture, scene.debug.view, preset_dir, paths_.assets_dir, prefix, texture_cache_, memory_,
                         report.asset_errors, report.warnings);
    const TextureSet& ts = *og.textures;
    const BoundTextures bound{ts.slot(TextureRole::Diffuse) != nullptr, ts.slot(TextureRole::Normal) != nullptr,
                              ts.slot(TextureRole::Height) != nullptr, ts.slot(TextureRole::Specular) != nullptr,
                              skybox_.ready()};
    const ProgramVariant variant = variantFor(scene, obj, preset_dir, bound);
    variantWarnings(scene, obj, prefix, bound, variant, report.warnings);

    const MeshRequest got = mesh_cache_.request(obj.mesh, preset_dir, variant.readsTangents(), report.warnings);
    if (const MeshEntry* e = got.entry) {
        og.mesh = e->mesh;
        og.mesh_settings = obj.mesh;
        og.mesh_path = e->path;
        og.materials = e->materials;
        og.info = e->info;
        og.mesh_dependencies = e->dependencies;
    }
    if (got.error) report.asset_errors.push_back({prefix + "mesh.source", *got.error});
    if (got.cancelled)
        report.warnings.push_back("warning: " + prefix + "mesh.source: loading " + got.path +
                                  " was cancelled; F5 (reload all) loads it again");
    report.loading |= got.loading;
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

std::optional<MeshSettings> Renderer::drawnMesh(size_t object) const {
    return object < objects_.size() && objects_[object].mesh ? objects_[object].mesh_settings : std::nullopt;
}

Renderer::~Renderer() = default;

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
                               texture_cache_, memory_, errors, report.warnings, &embedded);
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
            setObjectUniforms(*p, scene, obj, frame);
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
        setObjectUniforms(*p, scene, obj, frame, &part.surface);
        if (hooks && hooks->uniforms) hooks->uniforms(*p, int(k));
        og.mesh->drawTriangleRange(part.range.first, part.range.count, copies);
        ++draw_calls_;
    }
    if (!og.parts.empty()) og.textures->bind(obj.texture);
    if (og.mesh->hasLinesOrPoints() && (!hooks || hooks->lines_and_points)) {
        if (const CachedProgram* u = programs_.find(og.unlit_key)) {
            glUseProgram(u->id());
            setObjectUniforms(*u, scene, obj, frame);
            glPointSize(4.0f);
            og.mesh->drawLines(copies);
            og.mesh->drawPoints(copies);
            draw_calls_ += 2;
        }
    }
}

PassContext Renderer::passContext() {
    return PassContext{programs_, [this](size_t i) -> const GpuMesh* {
                           return i < objects_.size() ? objects_[i].mesh.get() : nullptr;
                       }};
}

void Renderer::draw(const Scene& scene, const FrameInput& frame) {
    trial_.setFramePixels(double(frame.width) * double(frame.height));
    draw_calls_ = 0;
    if (fresh_trials_) awaitFreshTrials(scene, frame);
    drawFrame(scene, frame);
}

// The first frame after programs were sent to their trial: this thread generates their code while the
// worker tries them (warmUpTrials), then waits a moment for the verdicts. An ordinary program's comes in
// about 15 ms on the reload benchmark, and this frame then draws with it; a slower trial is left to
// come in later (settleProgramTrials), and the frames go on with the last good programs meanwhile.
void Renderer::awaitFreshTrials(const Scene& scene, const FrameInput& frame) {
    fresh_trials_ = false;
    if (!worker_) return;
    warmUpTrials(scene, frame);
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(kTrialWaitMs);
    while (programs_.trialsPending()) {
        std::vector<TrialVerdict> verdicts = worker_->waitUntil(until);
        if (verdicts.empty()) break;
        settled_in_draw_ += programs_.settleTrials(verdicts);
    }
}

// The programs on trial, drawn with the frame's state but no fragment (rasterizer discard, one triangle):
// llvmpipe generates a program's code at its first draw (10-20 ms on the reload benchmark), which this
// does while the worker runs the trial. ProgramCache::warmUpCandidate says when that is safe.
void Renderer::warmUpTrials(const Scene& scene, const FrameInput& frame) {
    glViewport(frame.origin_x, frame.origin_y, frame.width, frame.height);
    skybox_.bind();
    glEnable(GL_RASTERIZER_DISCARD);
    for (size_t i = 0; i < scene.objects.size() && i < objects_.size(); ++i) {
        const SceneObject& obj = scene.objects[i];
        const ObjectGpu& og = objects_[i];
        if (!obj.visible || !og.mesh || !og.variant || !og.parts.empty()) continue;
        const CachedProgram* next = programs_.warmUpCandidate(og.program_key);
        if (!next) continue;
        applyRasterState(effectiveShading(scene, obj), effectiveDepth(scene, obj));
        og.textures->bind(obj.texture);
        glUseProgram(next->id());
        setObjectUniforms(*next, scene, obj, frame);
        og.mesh->drawTriangleRange(0, 1, 1);
        og.textures->unbind();
    }
    glDisable(GL_RASTERIZER_DISCARD);
    glUseProgram(0);
    restoreRasterState();
    skybox_.unbind();
}

PickResult Renderer::pick(const Scene& scene, const FrameInput& frame, int x, int y) {
    return picker_.pick(scene, frame, x, y, passContext(), overlays_);
}

Renderer::SkyMatrices Renderer::skyMatrices(const Scene& scene, const FrameInput& frame) {
    // The sky is directions, not places: a perspective view of them even for an orthographic camera.
    CameraSettings cam = scene.camera;
    cam.projection = Projection::Perspective;
    return {viewMatrix(scene.camera), projectionMatrix(cam, float(frame.width) / float(std::max(frame.height, 1)))};
}

void Renderer::drawSky(const Scene& scene, const FrameInput& frame) {
    if (!skybox_.ready()) return;
    if (const CachedProgram* sky = programs_.get(skyboxVariant())) {
        const SkyMatrices m = skyMatrices(scene, frame);
        skybox_.draw(*sky, m.view, m.projection);
    }
}

void Renderer::drawFrame(const Scene& scene, const FrameInput& frame) {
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

    drawSky(scene, frame);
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
    const int overlay_calls =
        overlays_.draw(scene, frame, passContext(), [this](const Scene& s, const FrameInput& f) { drawFrame(s, f); });
    draw_calls_ += overlay_calls;
}

bool Renderer::reloadChanged(const std::set<std::string>& files) {
    bool any = mesh_cache_.reloadChanged(files);
    any |= programs_.rebuildUsing(files) > 0;
    any |= texture_cache_.forget(files);
    any |= skybox_.reloadChanged(files);
    return any;
}

void Renderer::reloadAll() {
    mesh_cache_.reloadAll();
    programs_.rebuildAll();
    texture_cache_.forgetAll();
    skybox_.reloadAll();
}

std::vector<std::string> Renderer::programFiles(size_t object) const {
    if (object >= objects_.size() || !objects_[object].variant) return {};
    std::vector<std::string> out;
    auto add = [&](const std::string& f) {
        if (f.empty()) return;
        const std::string p = std::filesystem::absolute(f).lexically_normal().string();
        if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    };
    const auto stages = programs_.stageFiles(*objects_[object].variant);
    for (const auto& [stage, path] : stages)
        if (stage == GL_FRAGMENT_SHADER) add(path);
    for (const auto& [stage, path] : stages)
        if (stage != GL_FRAGMENT_SHADER) add(path);
    for (const std::string& f : programs_.filesOf(objects_[object].program_key)) add(f);
    return out;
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
