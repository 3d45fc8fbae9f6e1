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

    // Which files a variant is built from.
    std::vector<std::pair<GLenum, std::string>> stageFiles(const ProgramVariant& variant) const;

    // A check a newly built program must pass before it replaces the last good
    // one (the window's watchdog draw, renderer.h): an error message rejects it.
    using Trial = std::function<std::optional<std::string>(const CachedProgram&, const ProgramVariant&)>;
    void setTrial(Trial trial) { trial_ = std::move(trial); }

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
    };
    void build(Entry& entry);

    std::string shader_dir_;
    bool preset_includes_ = true;
    std::map<std::string, Entry> entries_;
    uint64_t builds_ = 0;
    Trial trial_;
};

}  // namespace sp
