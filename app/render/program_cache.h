// Shader programs specialized per scene, built on first use and kept.
//
// On llvmpipe every shader instruction is CPU time, so rather than branch on
// uniforms each program is compiled for one combination of: shading model,
// number of enabled lights, vertex colours, toon levels, fog, debug view.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "gl/shader_program.h"
#include "scene/scene.h"

namespace sp {

enum class ProgramKind { Flat, Gouraud, Phong, Unlit };

struct ProgramVariant {
    ProgramKind kind = ProgramKind::Phong;
    int num_lights = 1;
    bool vertex_color = false;
    int toon_levels = 0;
    bool fog = false;
    DebugView debug = DebugView::Shaded;

    std::vector<std::string> defines() const;  // "#define NUM_LIGHTS 2", ...
    std::string key() const;                   // unique per variant
    std::string name() const;                  // for labels and messages
};

// The variant that draws `scene`'s triangles.
ProgramVariant variantFor(const Scene& scene);

// A linked program and the locations of its uniforms, looked up once.
class CachedProgram {
public:
    explicit CachedProgram(gl::Program program) : program_(std::move(program)) {}
    GLuint id() const { return program_.id(); }
    GLint location(const std::string& uniform) const;

private:
    gl::Program program_;
    mutable std::unordered_map<std::string, GLint> locations_;
};

class ProgramCache {
public:
    explicit ProgramCache(std::string shader_dir) : shader_dir_(std::move(shader_dir)) {}

    // The program for `variant`, or null with its diagnostics when it does not
    // build. A failure is remembered too, so a broken shader is not rebuilt
    // every frame.
    const CachedProgram* get(const ProgramVariant& variant, std::vector<gl::Diagnostic>* errors = nullptr);

    // Which files a variant is built from, relative to the shader directory.
    static std::vector<std::pair<GLenum, std::string>> stageFiles(ProgramKind kind);

    const std::string& shaderDir() const { return shader_dir_; }
    size_t size() const { return entries_.size(); }

private:
    struct Entry {
        std::unique_ptr<CachedProgram> program;
        std::vector<gl::Diagnostic> diagnostics;
    };
    std::string shader_dir_;
    std::map<std::string, Entry> entries_;
};

}  // namespace sp
