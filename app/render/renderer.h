// The renderer: reads a Scene and draws it into the bound framebuffer.
//
// It owns the GPU side (mesh, programs) and reconciles it with the scene in
// prepare(): a changed [mesh] reloads the mesh, a changed shading setting
// picks another cached program variant. Time, frame index and framebuffer
// size are inputs (FrameInput); nothing here reads a clock, GLFW or ImGui.
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gl/shader_program.h"
#include "io/asset_error.h"
#include "io/model_loader.h"
#include "render/gpu_mesh.h"
#include "render/offscreen_target.h"
#include "render/program_cache.h"
#include "render/skybox.h"
#include "render/texture_set.h"
#include "scene/scene.h"

namespace sp {

struct ResourcePaths {
    std::string shader_dir;
    std::string assets_dir;
};

struct FrameInput {
    int width = 1;
    int height = 1;
    double time_seconds = 0.0;
    uint64_t frame_index = 0;
};

// What prepare() found wrong or worth saying. On any error, the previous
// good mesh and program stay in use.
struct PrepareReport {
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
    size_t triangles = 0;
    size_t vertices = 0;
    std::string program;  // the variant in use
};

class Renderer {
public:
    explicit Renderer(ResourcePaths paths, ModelImportLimits model_limits = {});

    // `preset_dir` anchors relative mesh paths.
    PrepareReport prepare(const Scene& scene, const std::string& preset_dir);

    // Draws with the last good mesh and program; clears to the background when
    // there are none yet.
    void draw(const Scene& scene, const FrameInput& frame);

    RenderStats stats() const;

    // Live reload: rebuild the programs that read any of `files`, and reload
    // the mesh if it is one of them; the next prepare() reconciles. Returns
    // whether anything was affected.
    bool reloadChanged(const std::set<std::string>& files);
    void reloadAll();
    // Every file the current programs and mesh came from (or looked for).
    std::set<std::string> watchedFiles() const;
    // The custom program's own uniforms, for the UI; empty for built-in models.
    std::vector<CustomUniform> customUniforms();
    uint64_t programBuilds() const { return programs_.builds(); }
    // Whether the picture changes with time alone: the program in use reads `time`.
    bool animated();
    // The window's watchdog: from now on every newly built program first draws
    // the current mesh into a 64x64 target, and a fence is waited on for at
    // most `seconds`; a program that does not finish is rejected ("a shader may
    // loop forever") and the last good one keeps drawing. docs/reliability.md
    // says what this can and cannot stop on llvmpipe and on a GPU driver.
    void enableProgramTrials(double seconds);

    // The loaded textures, for the UI's previews and the driver's limits.
    const TextureSet& textures() const { return textures_; }

private:
    struct MeshKey {
        std::string source, resolved_path;
        int resolution;
        bool fit;
        bool tangents;  // computed only when a program reads them: 25 ms for a 66k-vertex sphere
        // The same mesh, with tangents if `wanted` needs them (a mesh with tangents serves a scene without).
        bool serves(const MeshKey& wanted) const {
            return source == wanted.source && resolved_path == wanted.resolved_path &&
                   resolution == wanted.resolution && fit == wanted.fit && (tangents || !wanted.tangents);
        }
    };
    void setUniforms(const CachedProgram& program, const Scene& scene, const FrameInput& frame) const;
    std::optional<std::string> trialDraw(const CachedProgram& program);

    ResourcePaths paths_;
    ModelImportLimits model_limits_;
    ProgramCache programs_;
    TextureSet textures_;
    Skybox skybox_;
    std::unique_ptr<GpuMesh> mesh_;
    std::optional<MeshKey> mesh_key_;
    std::optional<ProgramVariant> variant_;  // last good one
    std::string mesh_path_;                  // the model file of the mesh, "" for built-ins
    double trial_seconds_ = 0.0;             // 0: no trials (headless has --timeout instead)
    std::optional<Scene> trial_scene_;       // the scene of the last prepare(), for trial draws
    std::unique_ptr<OffscreenTarget> trial_target_;
};

}  // namespace sp
