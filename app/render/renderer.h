// The renderer: reads a Scene and draws it into the bound framebuffer.
//
// It owns the GPU side (mesh, programs) and reconciles it with the scene in
// prepare(): a changed [mesh] reloads the mesh, a changed shading setting
// picks another cached program variant. Time, frame index and framebuffer
// size are inputs (FrameInput); nothing here reads a clock, GLFW or ImGui.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "geometry/mesh_analysis.h"
#include "gl/shader_program.h"
#include "io/asset_error.h"
#include "io/load_progress.h"
#include "io/model_loader.h"
#include "platform/gl_context.h"
#include "render/debug_overlays.h"
#include "render/frame_input.h"
#include "render/gpu_mesh.h"
#include "render/mesh_cache.h"
#include "render/offscreen_target.h"
#include "render/picker.h"
#include "render/probe_sample.h"
#include "render/program_cache.h"
#include "render/program_trial.h"
#include "render/trial_worker.h"
#include "render/skybox.h"
#include "render/texture_set.h"
#include "scene/file_material.h"
#include "scene/scene.h"

namespace sp {

struct ResourcePaths {
    std::string shader_dir;
    std::string assets_dir;
    bool preset_includes = true;  // the preset's folder is an #include root (ProgramCache::setPresetIncludes)
};

// FrameInput: render/frame_input.h.

// What prepare() found wrong or worth saying. On any error, the previous
// good mesh and program stay in use.
struct PrepareReport {
    bool loading = false;  // a model is loading in the background (Renderer::setAsyncLoads)
    std::vector<gl::Diagnostic> shader_errors;
    std::vector<AssetProblem> asset_errors;  // by the preset key that names the asset
    std::vector<std::string> warnings;

    bool ok() const { return shader_errors.empty() && asset_errors.empty(); }
};

// A warning of PrepareReport as the user reads it. The renderer's own
// ("warning: texture.min_filter ...") are about preset keys: they get the
// preset's path in front; those about a model file already name it.
std::string attributedWarning(const std::string& warning, const std::string& preset_path);

struct RenderStats {
    size_t triangles = 0;  // of one copy of the object's mesh
    size_t vertices = 0;
    std::string program;  // the variant in use
};

// MeshInfo and LoadingStatus: render/mesh_cache.h.

// PickResult: render/picker.h.

// slowTrialRejection, the watchdog's second check: render/program_trial.h.

class Renderer {
public:
    explicit Renderer(ResourcePaths paths, ModelImportLimits model_limits = {});
    ~Renderer();  // abandons background loads and waits for their threads
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Model files load on a worker thread (the window): prepare() starts the load and the object keeps
    // drawing its last mesh; pollLoads() (each frame, on the GL thread) uploads a finished one in slices
    // and says when one is ready, for another prepare() to use it. Off (headless): prepare() loads.
    void setAsyncLoads(bool on) { mesh_cache_.setAsyncLoads(on); }
    // With a context sharing this one's objects, the worker also uploads the mesh (its buffers);
    // without, pollLoads() uploads it in slices on the GL thread.
    void setUploadContext(SharedUploadContext* context) { mesh_cache_.setUploadContext(context); }
    bool pollLoads() { return mesh_cache_.pollLoads(); }
    LoadingStatus loading() const { return mesh_cache_.loading(); }
    // Esc / Cancel: every load under way is abandoned; the objects keep the meshes they draw.
    void cancelLoads() { mesh_cache_.cancelLoads(); }
    // The [mesh] settings of the mesh object `i` draws now; nullopt when it has none.
    std::optional<MeshSettings> drawnMesh(size_t object) const;
    // Headless: hears the phases of each (synchronous) load, and LoadPhase::Done at its end, with the
    // seconds since it started.
    using LoadObserver = MeshCache::LoadObserver;
    void setLoadObserver(LoadObserver observer) { mesh_cache_.setLoadObserver(std::move(observer)); }

    // `preset_dir` anchors relative mesh paths. Every object's mesh and
    // textures are loaded once per distinct file and options, and shared.
    PrepareReport prepare(const Scene& scene, const std::string& preset_dir);

    // Draws the visible objects in scene order with their last good mesh and
    // program; clears to the background when there are none.
    void draw(const Scene& scene, const FrameInput& frame);

    // The object (or light marker) drawn at pixel (x, y), counted from the
    // bottom-left: an ID buffer of the frame, read at that one pixel.
    PickResult pick(const Scene& scene, const FrameInput& frame, int x, int y);

    // The pixel inspector's probe of pixel (x, y), counted from the bottom-left, in a frame drawn as
    // draw() draws it: the fragment that won the pixel, with its quantities, from the probe variants
    // of the objects' programs (render/renderer_probe.cpp); nullopt outside the frame. Binds its own
    // target and restores the caller's framebuffer and viewport. `framebuffer`: the frame's pixel there
    // (0..255), when the caller has it; if the probe's own colour differs from it, the probe is drawn
    // again the slow exact way (renderer_probe.cpp says why).
    std::optional<ProbeSample> probe(const Scene& scene, const FrameInput& frame, int x, int y,
                                     std::optional<std::array<int, 3>> framebuffer = std::nullopt);

    RenderStats stats(size_t object = 0) const;
    // The mesh inspector's figures of an object's mesh; null before it loaded. Counting edges and
    // defects walks the whole mesh once per load: on when setAnalyzeMeshes(true) (the window, --mesh-info).
    std::shared_ptr<const MeshInfo> meshInfo(size_t object) const;
    void setAnalyzeMeshes(bool on) { mesh_cache_.setAnalyzeMeshes(on); }
    // Draw calls of the last draw(): one per visible object (and its lines and points), however many instances.
    int drawCalls() const { return draw_calls_; }
    size_t meshesLoaded() const { return mesh_cache_.size(); }
    size_t texturesLoaded() const { return texture_cache_.size(); }

    // Live reload: rebuild the programs that read any of `files`, and reload
    // the meshes and textures read from them (every object using one); the
    // next prepare() reconciles. Returns whether anything was affected.
    bool reloadChanged(const std::set<std::string>& files);
    void reloadAll();
    // Every file the current programs, meshes and textures came from (or looked for).
    std::set<std::string> watchedFiles() const;
    // The files an object's program is built from, for the shader editor: its fragment shader, then its
    // other stages, then each file they include; empty for no such object.
    std::vector<std::string> programFiles(size_t object) const;
    // The custom program's own uniforms, for the UI; empty for built-in models.
    std::vector<CustomUniform> customUniforms();
    uint64_t programBuilds() const { return programs_.builds(); }
    // Whether the picture changes with time alone: a program in use reads `time`.
    bool animated();
    // The window's watchdog (render/program_trial.h): from now on every newly built program first draws
    // a 64x64 test frame, waited on for at most `seconds`; a program that does not finish, or would take
    // over 10 x `seconds` a frame of the window's size, is rejected and the last good one keeps drawing.
    // With `context` (it makes a GL context on the calling thread) the test frames are drawn on a worker
    // thread in that context (render/trial_worker.h), `wake` called after each verdict; without it, in
    // this renderer's context.
    void enableProgramTrials(double seconds, TrialWorker::ContextFactory context = {}, std::function<void()> wake = {});
    // Takes the worker's verdicts: true when a program changed (passed, or rejected with its message), so
    // that the scene is prepared again. Each frame, before prepare().
    bool settleProgramTrials();
    // Whether a newly built program still waits for its verdict (the last good one draws meanwhile).
    bool programTrialsPending() const;

    // An object's loaded textures, for the UI's previews; null when there is no such object.
    const TextureSet* textures(size_t object) const;
    // The driver's GL_MAX_TEXTURE_MAX_ANISOTROPY.
    float maxAnisotropy() const { return max_anisotropy_; }

private:
    // One material's triangles of a model drawn with the file's materials.
    struct PartGpu {
        MeshPart range;
        std::string material;  // the file's name for it
        Surface surface;       // the file's material under the preset's keys
        std::unique_ptr<TextureSet> textures;
        std::optional<ProgramVariant> variant;
        std::string program_key;
    };
    // The GPU side of one object.
    struct ObjectGpu {
        std::shared_ptr<GpuMesh> mesh;  // the last good one
        std::optional<MeshSettings> mesh_settings;  // what `mesh` was loaded for
        std::string mesh_path;
        std::unique_ptr<TextureSet> textures;
        std::optional<ProgramVariant> variant;  // last good one
        // ProgramCache keys of `variant` and of its unlit twin (lines and points), made in prepare():
        // a key formats every #define, too much to redo per object per frame.
        std::string program_key, unlit_key;
        std::shared_ptr<const ModelMaterials> materials;
        std::shared_ptr<const MeshInfo> info;
        std::vector<std::string> mesh_dependencies;
        std::vector<PartGpu> parts;  // empty: the whole mesh with the object's own surface
    };
    // The parts of a model drawn with its file's materials: their textures and programs.
    template <class ProgramFor>
    void prepareParts(const Scene& scene, size_t index, const std::string& preset_dir, PrepareReport& report,
                      ProgramFor&& program);
    // Draws one object's triangles (and its lines and points) with its state.
    // What a pass other than the frame's (the pixel inspector's) changes of drawObject: the program each
    // part is drawn with, from the one the frame would use and its variant (null: the part is skipped),
    // the uniforms it sets after the frame's (`part`: -1 the whole object, else the file material's index),
    // and whether lines and points are drawn.
    struct DrawHooks {
        std::function<const CachedProgram*(const CachedProgram& frame_program, const ProgramVariant& variant)> program;
        std::function<void(const CachedProgram& program, int part)> uniforms;
        bool lines_and_points = true;
    };
    void drawObject(const Scene& scene, size_t index, const FrameInput& frame, const CachedProgram& program,
                    const DrawHooks* hooks = nullptr);
    void awaitFreshTrials(const Scene& scene, const FrameInput& frame);
    void warmUpTrials(const Scene& scene, const FrameInput& frame);
    // The scene and its overlays into the bound framebuffer, adding to draw_calls_ (draw() and the
    // observer's inset).
    void drawFrame(const Scene& scene, const FrameInput& frame);
    // The sky's camera: the scene's view, and a perspective projection even for an orthographic camera.
    struct SkyMatrices {
        glm::mat4 view, projection;
    };
    static SkyMatrices skyMatrices(const Scene& scene, const FrameInput& frame);
    // The skybox, when one is loaded, behind everything (no depth written).
    void drawSky(const Scene& scene, const FrameInput& frame);
    // What the overlays and picking read of the objects: the programs and each object's mesh.
    PassContext passContext();
    ProgramCache::TrialStart startTrial(const ProgramCache::TrialInput& in);
    std::optional<std::string> trialDraw(const CachedProgram& program, const ProgramVariant& variant);
    // The probe's two passes at pixel (x, y), and what they wrote there (render/renderer_probe.cpp).
    struct ProbeOutputs;
    void probePasses(const Scene& scene, const FrameInput& frame, int x, int y, bool exact, ProbeOutputs& out);
    void describeFragment(const Scene& scene, const ProbeOutputs& out, ProbeSample& sample) const;
    void describeSky(const Scene& scene, const FrameInput& frame, int x, int y, ProbeSample& sample) const;
    // Prepares one object: its textures, program variant (and the warnings about them) and mesh.
    template <class ProgramFor>
    void prepareObject(const Scene& scene, size_t index, const std::string& preset_dir, PrepareReport& report,
                       ProgramFor&& program);

    ResourcePaths paths_;
    ModelImportLimits model_limits_;
    ProgramCache programs_;
    SceneMemory memory_;                       // --scene-memory-limit: counted anew by each prepare()
    TextureCache texture_cache_;
    Skybox skybox_;
    MeshCache mesh_cache_;                     // meshes by their [mesh] keys, and the background loads
    std::vector<ObjectGpu> objects_;           // one per scene object, in order
    DebugOverlays overlays_;                   // [debug] views drawn over the frame
    Picker picker_;
    float max_anisotropy_ = 1.0f;
    int draw_calls_ = 0;
    ProgramTrial trial_;
    std::unique_ptr<TrialWorker> worker_;  // null: trials in this context, or none
    uint64_t trial_ids_ = 0;
    bool fresh_trials_ = false;  // programs were sent to trial since the last draw()
    int settled_in_draw_ = 0;    // verdicts draw() took, for settleProgramTrials()
    static constexpr int kTrialWaitMs = 25;  // how long the first frame after a rebuild waits for verdicts
};

}  // namespace sp
