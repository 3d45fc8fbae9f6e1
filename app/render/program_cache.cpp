#include "render/program_cache.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "core/text_scan.h"
#include "scene/schema.h"

namespace sp {

namespace fs = std::filesystem;

std::string ProgramVariant::name() const {
    const char* kinds[] = {"flat", "gouraud", "phong", "unlit", "custom", "skybox", "id", "normal lines", "gizmo"};
    std::string n = kinds[static_cast<int>(kind)];
    if (kind == ProgramKind::Skybox || kind == ProgramKind::Gizmo) return n;
    if (kind == ProgramKind::Custom)
        n += " " + fs::path(vertex_path).filename().string() + " + " + fs::path(fragment_path).filename().string();
    return n + " (" + flagNames(*this) + ")";
}

// What an object asks for but cannot have, or has but its shading model leaves out.
void variantWarnings(const Scene& scene, const SceneObject& obj, const std::string& prefix, const BoundTextures& bound,
                     const ProgramVariant& variant, std::vector<std::string>& warnings) {
    const ShadingSettings shading = effectiveShading(scene, obj);
    if (obj.normal_map.enabled && !bound.normal)
        warnings.push_back("warning: " + prefix + "normal_map.enabled = true, but " + prefix +
                           "texture.normal is empty: no normal map to apply");
    if (obj.parallax.mode != ParallaxMode::Off && !bound.height)
        warnings.push_back("warning: " + prefix + "parallax.mode = \"" + toString(obj.parallax.mode) + "\", but " +
                           prefix + "texture.height is empty: parallax needs a height map");
    if ((obj.normal_map.enabled && bound.normal && !variant.normal_mapping) ||
        (obj.parallax.mode != ParallaxMode::Off && bound.height && variant.parallax == ParallaxMode::Off))
        warnings.push_back("warning: " + prefix + "normal mapping and parallax work per fragment; shading.model = \"" +
                           toString(shading.model) + "\" lights per " +
                           (shading.model == ShadingModel::Flat ? "triangle" : "vertex") + " and ignores them (use \"phong\")");
}

std::string ProgramVariant::key() const {
    std::string k = std::to_string(static_cast<int>(kind)) + "|" + vertex_path + "|" + fragment_path + "|" + preset_dir;
    for (const auto& d : defines()) k += "|" + d;
    return k;
}

ProgramVariant variantFor(const Scene& scene, const SceneObject& object, const std::string& preset_dir,
                          const BoundTextures& bound) {
    ProgramVariant v;
    const ShadingSettings shading = effectiveShading(scene, object);
    switch (shading.model) {
        case ShadingModel::Flat: v.kind = ProgramKind::Flat; break;
        case ShadingModel::Gouraud: v.kind = ProgramKind::Gouraud; break;
        case ShadingModel::Phong: v.kind = ProgramKind::Phong; break;
        case ShadingModel::Custom: v.kind = ProgramKind::Custom; break;
    }
    if (v.kind == ProgramKind::Custom) {
        auto resolve = [&](const std::string& p) {
            fs::path path(p);
            return (path.is_absolute() ? path : fs::path(preset_dir) / path).lexically_normal().string();
        };
        v.vertex_path = resolve(scene.shading.vertex);
        v.fragment_path = resolve(scene.shading.fragment);
        v.preset_dir = preset_dir.empty() ? std::string(".") : preset_dir;
    }
    v.num_lights = 0;
    for (const Light& l : scene.lights) v.num_lights += l.enabled ? 1 : 0;
    v.vertex_color = object.material.use_vertex_color;
    v.toon_levels = shading.toon_levels;
    v.toon_target = shading.toon_target;
    v.fog = scene.fog.enabled;
    v.debug = scene.debug.view;
    // light_N names the preset's light N; the shader counts only the enabled ones.
    if (const int n = debugViewLight(v.debug); n >= 0 && size_t(n) < scene.lights.size() && scene.lights[size_t(n)].enabled) {
        v.debug_light = 0;
        for (int i = 0; i < n; ++i) v.debug_light += scene.lights[size_t(i)].enabled ? 1 : 0;
    }
    v.diffuse_map = bound.diffuse;
    v.specular_map = bound.specular;
    const bool per_fragment = v.kind == ProgramKind::Phong || v.kind == ProgramKind::Custom;
    v.normal_mapping = per_fragment && object.normal_map.enabled && bound.normal;
    if (per_fragment && bound.height) v.parallax = object.parallax.mode;
    v.instanced = object.instances.total() > 1;
    v.show_backfaces = scene.debug.show_backfaces;
    if (scene.environment.reflect > 0.0f) v.environment = bound.skybox ? 2 : 1;
    return v;
}

namespace {

// `uniform TYPE NAME [= ...]; // ui: WORDS`: the name and the words, scanned
// left to right (no regex: a 100,000-character line costs linear time).
std::optional<std::pair<std::string_view, std::string_view>> scanAnnotation(std::string_view line) {
    LineScanner s(line);
    s.skipSpace();
    if (!s.eatWord("uniform")) return std::nullopt;
    s.skipSpace();
    if (s.identifier().empty()) return std::nullopt;
    s.skipSpace();
    std::string_view name = s.identifier();
    if (name.empty()) return std::nullopt;
    s.skipSpace();
    if (s.eat('=')) {
        if (!s.until(';')) return std::nullopt;
    } else if (!s.eat(';')) {
        return std::nullopt;
    }
    s.skipSpace();
    if (!s.eat('/') || !s.eat('/')) return std::nullopt;
    s.skipSpace();
    if (!s.eatWord("ui") || !s.eat(':')) return std::nullopt;
    s.skipSpace();
    return std::make_pair(name, s.rest());
}

}  // namespace

std::map<std::string, CustomUniform> parseUniformAnnotations(const std::string& glsl) {
    std::map<std::string, CustomUniform> out;
    std::string_view rest(glsl);
    while (!rest.empty()) {
        const size_t nl = rest.find('\n');
        std::string_view line = rest.substr(0, nl);
        rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
        auto found = scanAnnotation(line);
        if (!found) continue;
        CustomUniform u;
        u.name = std::string(found->first);
        std::vector<float> numbers;
        LineScanner words(found->second);
        for (;;) {
            words.skipSpace();
            if (words.atEnd()) break;
            const std::string w(words.token());
            if (w == "color" || w == "colour") {
                u.color = true;
                continue;
            }
            // Numbers only: a word that is not one (or is not finite) is ignored.
            char* end = nullptr;
            const float f = std::strtof(w.c_str(), &end);
            if (end && *end == '\0' && end != w.c_str() && std::isfinite(f)) numbers.push_back(f);
        }
        if (numbers.size() >= 2) {
            u.min = std::min(numbers[0], numbers[1]);
            u.max = std::max(numbers[0], numbers[1]);
        }
        u.defaults.assign(numbers.begin() + std::min<size_t>(2, numbers.size()), numbers.end());
        if (u.defaults.size() > 4) u.defaults.resize(4);
        out[u.name] = u;
    }
    return out;
}

std::vector<std::pair<GLenum, std::string>> ProgramCache::stageFiles(const ProgramVariant& v) const {
    auto in = [&](const char* f) { return (fs::path(shader_dir_) / f).string(); };
    switch (v.kind) {
        case ProgramKind::Flat:
            return {{GL_VERTEX_SHADER, in("mesh.vert")}, {GL_GEOMETRY_SHADER, in("flat.geom")},
                    {GL_FRAGMENT_SHADER, in("flat.frag")}};
        case ProgramKind::Gouraud:
            return {{GL_VERTEX_SHADER, in("gouraud.vert")}, {GL_FRAGMENT_SHADER, in("gouraud.frag")}};
        case ProgramKind::Phong:
            return {{GL_VERTEX_SHADER, in("mesh.vert")}, {GL_FRAGMENT_SHADER, in("phong.frag")}};
        case ProgramKind::Unlit:
            return {{GL_VERTEX_SHADER, in("mesh.vert")}, {GL_FRAGMENT_SHADER, in("unlit.frag")}};
        case ProgramKind::Custom:
            return {{GL_VERTEX_SHADER, v.vertex_path}, {GL_FRAGMENT_SHADER, v.fragment_path}};
        case ProgramKind::Skybox:
            return {{GL_VERTEX_SHADER, in("skybox.vert")}, {GL_FRAGMENT_SHADER, in("skybox.frag")}};
        case ProgramKind::Id:
            return {{GL_VERTEX_SHADER, in("mesh.vert")}, {GL_FRAGMENT_SHADER, in("id.frag")}};
        case ProgramKind::Gizmo:
            return {{GL_VERTEX_SHADER, in("gizmo.vert")}, {GL_FRAGMENT_SHADER, in("gizmo.frag")}};
        case ProgramKind::NormalLines:
            return {{GL_VERTEX_SHADER, in("mesh.vert")}, {GL_GEOMETRY_SHADER, in("normal_lines.geom")},
                    {GL_FRAGMENT_SHADER, in("normal_lines.frag")}};
    }
    return {};
}

namespace {

// The uniforms of a custom program the renderer does not set, with their annotations.
std::vector<CustomUniform> introspect(GLuint program, const std::map<std::string, CustomUniform>& notes) {
    std::vector<CustomUniform> out;
    GLint count = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    for (GLint i = 0; i < count; ++i) {
        char name[256];
        GLsizei len = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, GLuint(i), sizeof name, &len, &size, &type, name);
        std::string n(name, size_t(len));
        if (n.rfind("gl_", 0) == 0 || size != 1 || n.find('[') != std::string::npos || n.find('.') != std::string::npos ||
            isRendererUniform(n))
            continue;
        int components = 0;
        switch (type) {
            case GL_FLOAT: case GL_INT: case GL_BOOL: components = 1; break;
            case GL_FLOAT_VEC2: components = 2; break;
            case GL_FLOAT_VEC3: components = 3; break;
            case GL_FLOAT_VEC4: components = 4; break;
            default: continue;  // samplers, matrices: no widget
        }
        CustomUniform u;
        if (auto it = notes.find(n); it != notes.end()) u = it->second;
        u.name = n;
        u.type = type;
        u.components = components;
        if (type == GL_BOOL) {
            u.min = 0.0f;
            u.max = 1.0f;
        }
        u.defaults.resize(size_t(components), u.defaults.empty() ? 0.0f : u.defaults.back());
        u.location = glGetUniformLocation(program, n.c_str());
        out.push_back(u);
    }
    return out;
}

}  // namespace

std::vector<CustomUniform> customUniformsOf(GLuint program, const std::string& glsl) {
    return introspect(program, parseUniformAnnotations(glsl));
}

void ProgramCache::build(Entry& entry) {
    ++builds_;
    entry.diagnostics.clear();
    entry.candidate.reset();  // a trial still running is for older text: its verdict no longer counts
    entry.trial_id = 0;
    std::vector<std::string> files;
    std::vector<gl::StageSource> stages;
    std::string all_text;
    try {
        for (auto& [stage, path] : stageFiles(entry.variant)) {
            std::vector<std::string> library{shader_dir_};
            if (preset_includes_ && !entry.variant.preset_dir.empty()) library.push_back(entry.variant.preset_dir);
            stages.push_back({stage, expandShaderFile(path, entry.variant.defines(), library, &files)});
            all_text += stages.back().source.text;
        }
    } catch (const IncludeError& e) {
        entry.diagnostics.push_back({e.file, e.line, e.message, {}});
    }
    // Keep watching what the last good program read, as well as what this try touched.
    for (const std::string& f : entry.files)
        if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
    entry.files = files;
    if (!entry.diagnostics.empty()) return;
    gl::BuildResult built = gl::buildProgram(stages, entry.variant.name());
    if (!built.program) {
        entry.diagnostics = std::move(built.diagnostics);
        return;
    }
    auto program = std::make_unique<CachedProgram>(std::move(*built.program));
    if (entry.variant.kind == ProgramKind::Custom) program->custom_uniforms = customUniformsOf(program->id(), all_text);
    std::string front;
    for (const gl::StageSource& stage : stages)
        if (stage.stage != GL_FRAGMENT_SHADER) front += stage.source.text;
    if (trial_) {
        entry.trial_file = stages.empty() || stages.back().source.files.empty() ? entry.variant.name()
                                                                               : stages.back().source.files.front();
        const TrialStart started = trial_({*program, entry.variant, stages, all_text, entry.program != nullptr});
        if (started.state == TrialStart::Rejected) {
            entry.diagnostics.push_back({entry.trial_file, 0, started.message, {}});
            return;  // the last good program stays
        }
        if (started.state == TrialStart::Pending) {
            entry.candidate = std::move(program);  // the last good program draws until the verdict
            entry.candidate_front = std::move(front);
            entry.trial_id = started.id;
            entry.warmed = false;
            return;
        }
    }
    entry.program = std::move(program);
    entry.program_front = std::move(front);
}

int ProgramCache::settleTrials(const std::vector<TrialVerdict>& verdicts) {
    int settled = 0;
    for (const TrialVerdict& v : verdicts) {
        for (auto& [key, entry] : entries_) {
            if (!entry.candidate || entry.trial_id != v.id) continue;
            if (v.rejection) entry.diagnostics.push_back({entry.trial_file, 0, *v.rejection, {}});
            else {
                entry.program = std::move(entry.candidate);
                entry.program_front = std::move(entry.candidate_front);
            }
            entry.candidate.reset();
            entry.trial_id = 0;
            ++settled;
        }
    }
    return settled;
}

const CachedProgram* ProgramCache::warmUpCandidate(const std::string& key) {
    auto it = entries_.find(key);
    if (it == entries_.end()) return nullptr;
    Entry& e = it->second;
    if (!e.candidate || e.warmed || !e.program || e.candidate_front != e.program_front) return nullptr;
    e.warmed = true;
    return e.candidate.get();
}

bool ProgramCache::trialsPending() const {
    return std::any_of(entries_.begin(), entries_.end(), [](const auto& e) { return e.second.candidate != nullptr; });
}

const CachedProgram* ProgramCache::get(const ProgramVariant& variant, std::vector<gl::Diagnostic>* errors) {
    const std::string key = variant.key();
    auto it = entries_.find(key);
    if (it == entries_.end()) {
        it = entries_.emplace(key, Entry{variant, nullptr, {}, {}, nullptr, 0, {}, {}, {}, false}).first;
        build(it->second);
    }
    if (errors) errors->insert(errors->end(), it->second.diagnostics.begin(), it->second.diagnostics.end());
    return it->second.program.get();
}

std::vector<std::string> ProgramCache::filesOf(const std::string& key) const {
    auto it = entries_.find(key);
    return it == entries_.end() ? std::vector<std::string>{} : it->second.files;
}

const CachedProgram* ProgramCache::find(const std::string& key) const {
    auto it = entries_.find(key);
    return it == entries_.end() ? nullptr : it->second.program.get();
}

int ProgramCache::rebuildUsing(const std::set<std::string>& changed) {
    int n = 0;
    for (auto& [key, entry] : entries_) {
        bool uses = std::any_of(entry.files.begin(), entry.files.end(), [&](const std::string& f) { return changed.count(f); });
        if (!uses) continue;
        build(entry);
        ++n;
    }
    return n;
}

int ProgramCache::rebuildAll() {
    for (auto& [key, entry] : entries_) build(entry);
    return int(entries_.size());
}

std::set<std::string> ProgramCache::files() const {
    std::set<std::string> out;
    for (const auto& [key, entry] : entries_) out.insert(entry.files.begin(), entry.files.end());
    return out;
}

}  // namespace sp
