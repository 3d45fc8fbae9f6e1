// Shader programs specialized per scene, built on first use and kept, and
// rebuilt when their files change.
//
// On llvmpipe every shader instruction is CPU time, so rather than branch on
// uniforms each program is compiled for one combination of: shading model,
// number of enabled lights, vertex colours, toon levels, fog, debug view,
// which texture maps are bound, normal mapping, parallax mode (the step
// count is a uniform: see shaders/textures.glsl),
// environment reflection.
// A rebuild that fails keeps the last good program in use and reports why.
#pragma once

#include <map>
#include <memory>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "gl/shader_program.h"
#include "render/uniform_table.h"
#include "render/variant_flags.h"
#include "scene/scene.h"

namespace sp {

enum class ProgramKind { Flat, Gouraud, Phong, Unlit, Custom, Skybox, Id, NormalLines, Gizmo };

// A program: its kind and files, and the flags it is specialized for (render/variant_flags.h).
struct ProgramVariant : VariantFlags {
    ProgramKind kind = ProgramKind::Phong;
    std::string vertex_path, fragment_path;  // Custom only, resolved
    std::string preset_dir;                  // Custom only: a folder its includes may come from

    // The flags' #defines (variant_flags.h's table).
    std::vector<std::string> defines() const { return flagDefines(*this); }
    // Whether the program reads vertex tangents (attribute 3): normal mapping,
    // parallax, the tangents view; a custom program may.
    bool readsTangents() const {
        return normal_mapping || parallax != ParallaxMode::Off || debug == DebugView::Tangents || kind == ProgramKind::Custom;
    }
    std::string key() const;                   // unique per variant
    std::string name() const;                  // for labels and messages
};

// What the scene has bound, beyond the Scene itself: which texture slots
// hold a texture and whether a skybox is loaded.
struct BoundTextures {
    bool diffuse = false, normal = false, height = false, specular = false, skybox = false;
};

// The variant that draws `object`'s triangles in `scene` (its shading: the
// scene's with the object's overrides); custom shader paths are taken
// relative to `preset_dir`. Normal mapping and parallax need per-fragment
// lighting: they are on for the Phong and custom models only.
ProgramVariant variantFor(const Scene& scene, const SceneObject& object, const std::string& preset_dir,
                          const BoundTextures& bound = {});

// What `object` asks for but has no map for (a normal map without texture.normal, parallax without
// texture.height), or has the maps for but `variant`'s shading model leaves out: warnings naming the keys.
void variantWarnings(const Scene& scene, const SceneObject& object, const std::string& key_prefix,
                     const BoundTextures& bound, const ProgramVariant& variant, std::vector<std::string>& warnings);

// An active uniform of a custom program that the renderer does not set: the
// UI shows a widget for it. Range and default come from an annotation on its
// declaration line: `uniform float wave; // ui: MIN MAX [DEFAULT...] [color]`.
struct CustomUniform {
    std::string name;
    GLenum type = GL_FLOAT;  // GL_FLOAT, GL_FLOAT_VEC2..4, GL_INT, GL_BOOL
    int components = 1;
    float min = 0.0f, max = 1.0f;
    std::vector<float> defaults;  // `components` values
    bool color = false;           // vec3/vec4 shown as a colour picker
    GLint location = -1;
};

// Reads `// ui:` annotations from GLSL text: name -> {min, max, defaults, color}.
std::map<std::string, CustomUniform> parseUniformAnnotations(const std::string& glsl);

// A linked program and the locations of its uniforms: the renderer's (render/uniform_table.h) resolved
// once, when it is made, into an array by UniformId.
class CachedProgram {
public:
    explicit CachedProgram(gl::Program program)
        : program_(std::move(program)), locations_(resolveUniformLocations(program_.id())) {}
    GLuint id() const { return program_.id(); }
    GLint location(UniformId uniform) const { return locations_[size_t(uniform)]; }
    const UniformLocations& locations() const { return locations_; }
    std::vector<CustomUniform> custom_uniforms;

private:
    gl::Program program_;
    UniformLocations locations_;
};

// The uniforms of a custom program that the renderer does not set, from the linked program and its
// text's `// ui:` annotations.
std::vector<CustomUniform> customUniformsOf(GLuint program, const std::string& glsl);

// A pending trial's outcome (ProgramCache::settleTrials): nullopt passed, else the rejection.
struct TrialVerdict {
    uint64_t id = 0;
    std::optional<std::string> rejection;
};

class ProgramCache {
public:
    explicit ProgramCache(std::string shader_dir) : shader_dir_(std::move(shader_dir)) {}

    // The program for `variant`: the last one that built. Null when none ever
    // did. `errors` gets the diagnostics of the latest build if it failed,
    // even when an older program is returned.
    const CachedProgram* get(const ProgramVariant& variant, std::vector<gl::Diagnostic>* errors = nullptr);
    // The last good program of a variant already asked for by get(), by its key(); null otherwise.
    // Builds nothing: for drawing, where the variant was reconciled earlier.
    const CachedProgram* find(const std::string& key) const;

    // Rebuilds every program that read one of `files` (or failed to find
    // one); returns how many. Built lazily otherwise.
    int rebuildUsing(const std::set<std::string>& files);
    int rebuildAll();

    // Every file a program was built from or looked for: what to watch.
    std::set<std::string> files() const;
    // Those of the variant of `key` (ProgramVariant::key()), in the order they were read; empty if none.
    std::vector<std::string> filesOf(const std::string& key) const;

    // Which files a variant is built from.
    std::vector<std::pair<GLenum, std::string>> stageFiles(const ProgramVariant& variant) const;

    // A check a newly built program must pass before it replaces the last good one (the window's
    // watchdog, Renderer::enableProgramTrials). The trial says at once that the program passed or was
    // rejected (with the message), or that its verdict comes later under `id`: the last good program
    // then keeps drawing until settleTrials() is given that verdict.
    struct TrialInput {
        const CachedProgram& program;
        const ProgramVariant& variant;
        const std::vector<gl::StageSource>& stages;  // the text as built, #includes expanded
        const std::string& text;                     // every stage's text (a custom program's annotations)
        bool has_last_good;
    };
    struct TrialStart {
        enum State { Passed, Rejected, Pending } state = Passed;
        std::string message;  // Rejected
        uint64_t id = 0;      // Pending
    };
    using Trial = std::function<TrialStart(const TrialInput&)>;
    void setTrial(Trial trial) { trial_ = std::move(trial); }
    // Takes verdicts of pending trials: a program that passed replaces the last good one, a rejection
    // becomes its variant's diagnostic. Verdicts on text rebuilt since are ignored. Returns how many counted.
    int settleTrials(const std::vector<TrialVerdict>& verdicts);
    bool trialsPending() const;
    // The program on trial for `key`, once, when its stages other than the fragment one are the last good
    // program's to the letter: the frame may then draw one triangle with it, rasterizer discard on, so that
    // llvmpipe generates its code while the trial runs. What executes is a vertex stage that draws every
    // frame already; the fragment stage, the one on trial, runs nowhere but in the trial. Null otherwise.
    const CachedProgram* warmUpCandidate(const std::string& key);

    // Off: an #include resolves beside the including file and in the shader folder only, never in the
    // preset's folder (--no-preset-includes: the grader renders a student's files beside a teacher's preset).
    void setPresetIncludes(bool on) { preset_includes_ = on; }

    const std::string& shaderDir() const { return shader_dir_; }
    size_t size() const { return entries_.size(); }
    uint64_t builds() const { return builds_; }

private:
    struct Entry {
        ProgramVariant variant;
        std::unique_ptr<CachedProgram> program;  // the last good one
        std::vector<gl::Diagnostic> diagnostics; // of the latest build, if it failed
        std::vector<std::string> files;
        std::unique_ptr<CachedProgram> candidate;  // built, waiting for its trial's verdict
        uint64_t trial_id = 0;
        std::string trial_file;  // the file a rejection names
        std::string program_front, candidate_front;  // the text of the stages before the fragment one
        bool warmed = false;                          // the candidate's code was generated (warmUpCandidate)
    };
    void build(Entry& entry);

    std::string shader_dir_;
    bool preset_includes_ = true;
    std::map<std::string, Entry> entries_;
    uint64_t builds_ = 0;
    Trial trial_;
};

}  // namespace sp
