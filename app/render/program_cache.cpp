#include "render/program_cache.h"

#include <filesystem>

namespace sp {

std::vector<std::string> ProgramVariant::defines() const {
    return {
        "#define NUM_LIGHTS " + std::to_string(num_lights),
        "#define USE_VERTEX_COLOR " + std::to_string(vertex_color ? 1 : 0),
        "#define TOON_LEVELS " + std::to_string(toon_levels),
        "#define FOG_ENABLED " + std::to_string(fog ? 1 : 0),
        "#define DEBUG_VIEW " + std::to_string(static_cast<int>(debug)),
    };
}

std::string ProgramVariant::name() const {
    const char* kinds[] = {"flat", "gouraud", "phong", "unlit"};
    return std::string(kinds[static_cast<int>(kind)]) + " (lights " + std::to_string(num_lights) +
           (vertex_color ? ", vertex colour" : "") + (toon_levels ? ", toon " + std::to_string(toon_levels) : "") +
           (fog ? ", fog" : "") + (debug != DebugView::Shaded ? std::string(", debug ") + toString(debug) : "") +
           ")";
}

std::string ProgramVariant::key() const {
    std::string k = std::to_string(static_cast<int>(kind));
    for (const auto& d : defines()) k += "|" + d;
    return k;
}

ProgramVariant variantFor(const Scene& scene) {
    ProgramVariant v;
    switch (scene.shading.model) {
        case ShadingModel::Flat: v.kind = ProgramKind::Flat; break;
        case ShadingModel::Gouraud: v.kind = ProgramKind::Gouraud; break;
        case ShadingModel::Phong: v.kind = ProgramKind::Phong; break;
    }
    v.num_lights = 0;
    for (const Light& l : scene.lights) v.num_lights += l.enabled ? 1 : 0;
    v.vertex_color = scene.material.use_vertex_color;
    v.toon_levels = scene.shading.toon_levels;
    v.fog = scene.fog.enabled;
    v.debug = scene.debug.view;
    return v;
}

GLint CachedProgram::location(const std::string& uniform) const {
    auto it = locations_.find(uniform);
    if (it != locations_.end()) return it->second;
    GLint loc = glGetUniformLocation(program_.id(), uniform.c_str());
    locations_.emplace(uniform, loc);
    return loc;
}

std::vector<std::pair<GLenum, std::string>> ProgramCache::stageFiles(ProgramKind kind) {
    switch (kind) {
        case ProgramKind::Flat:
            return {{GL_VERTEX_SHADER, "mesh.vert"}, {GL_GEOMETRY_SHADER, "flat.geom"}, {GL_FRAGMENT_SHADER, "flat.frag"}};
        case ProgramKind::Gouraud:
            return {{GL_VERTEX_SHADER, "gouraud.vert"}, {GL_FRAGMENT_SHADER, "gouraud.frag"}};
        case ProgramKind::Phong:
            return {{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}};
        case ProgramKind::Unlit:
            return {{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "unlit.frag"}};
    }
    return {};
}

const CachedProgram* ProgramCache::get(const ProgramVariant& variant, std::vector<gl::Diagnostic>* errors) {
    const std::string key = variant.key();
    auto it = entries_.find(key);
    if (it == entries_.end()) {
        Entry entry;
        std::vector<gl::StageSource> stages;
        try {
            for (auto& [stage, file] : stageFiles(variant.kind)) {
                auto path = (std::filesystem::path(shader_dir_) / file).string();
                stages.push_back({stage, expandShaderFile(path, variant.defines())});
            }
            gl::BuildResult built = gl::buildProgram(stages, variant.name());
            if (built.program) entry.program = std::make_unique<CachedProgram>(std::move(*built.program));
            else entry.diagnostics = std::move(built.diagnostics);
        } catch (const IncludeError& e) {
            entry.diagnostics.push_back({e.file, e.line, e.message, {}});
        }
        it = entries_.emplace(key, std::move(entry)).first;
    }
    if (!it->second.program && errors)
        errors->insert(errors->end(), it->second.diagnostics.begin(), it->second.diagnostics.end());
    return it->second.program.get();
}

}  // namespace sp
