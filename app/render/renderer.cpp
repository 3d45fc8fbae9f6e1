#include "render/renderer.h"

#include <cmath>
#include <sstream>

#include <glm/gtc/type_ptr.hpp>

#include "io/mesh_source.h"
#include "io/model_loader.h"
#include "render/offscreen_target.h"
#include "render/transforms.h"

namespace sp {

namespace {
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
    : paths_(std::move(paths)), model_limits_(model_limits), programs_(paths_.shader_dir) {}

void Renderer::enableProgramTrials(double seconds) {
    trial_seconds_ = seconds;
    programs_.setTrial([this](const CachedProgram& p) { return trialDraw(p); });
}

std::optional<std::string> Renderer::trialDraw(const CachedProgram& program) {
    if (!mesh_ || !trial_scene_) return std::nullopt;  // nothing to draw with yet
    GLint previous_fbo = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
    glGetIntegerv(GL_VIEWPORT, viewport);
    if (!trial_target_) trial_target_ = std::make_unique<OffscreenTarget>(64, 64, 0);
    trial_target_->bind();
    glViewport(0, 0, 64, 64);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    textures_.bind(trial_scene_->texture);
    skybox_.bind();
    glUseProgram(program.id());
    setUniforms(program, *trial_scene_, FrameInput{64, 64, 0.0, 0});
    mesh_->drawTriangles();
    glUseProgram(0);
    glBindVertexArray(0);
    textures_.unbind();
    skybox_.unbind();
    // The fence is passed when the GPU (llvmpipe's threads) has finished the draw.
    GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    const GLuint64 timeout_ns = GLuint64(trial_seconds_ * 1e9);
    const GLenum waited = glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, timeout_ns);
    glDeleteSync(fence);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous_fbo));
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
    return std::nullopt;
}

PrepareReport Renderer::prepare(const Scene& scene, const std::string& preset_dir) {
    PrepareReport report;
    if (trial_seconds_ > 0.0) trial_scene_ = scene;
    textures_.prepare(scene, preset_dir, paths_.assets_dir, report.asset_errors, report.warnings);
    skybox_.prepare(scene.skybox, preset_dir, paths_.assets_dir, report.asset_errors);
    BoundTextures bound{textures_.slot(TextureRole::Diffuse) != nullptr, textures_.slot(TextureRole::Normal) != nullptr,
                        textures_.slot(TextureRole::Height) != nullptr, textures_.slot(TextureRole::Specular) != nullptr,
                        skybox_.ready()};
    const ProgramVariant variant = variantFor(scene, preset_dir, bound);
    if (scene.normal_map.enabled && !bound.normal)
        report.warnings.push_back("warning: normal_map.enabled = true, but texture.normal is empty: no normal map to apply");
    if (scene.parallax.mode != ParallaxMode::Off && !bound.height)
        report.warnings.push_back("warning: parallax.mode = \"" + std::string(toString(scene.parallax.mode)) +
                                  "\", but texture.height is empty: parallax needs a height map");
    // What the scene asks for and has the maps for, but the shading model's variant leaves out.
    if ((scene.normal_map.enabled && bound.normal && !variant.normal_mapping) ||
        (scene.parallax.mode != ParallaxMode::Off && bound.height && variant.parallax == ParallaxMode::Off))
        report.warnings.push_back(std::string("warning: normal mapping and parallax work per fragment; shading.model = \"") +
                                  toString(scene.shading.model) + "\" lights per " +
                                  (scene.shading.model == ShadingModel::Flat ? "triangle" : "vertex") +
                                  " and ignores them (use \"phong\")");

    MeshKey key{scene.mesh.source, resolveMeshPath(scene.mesh.source, preset_dir, paths_.assets_dir),
                isBuiltinMesh(scene.mesh.source) ? scene.mesh.resolution : 0, effectiveFit(scene.mesh),
                variant.readsTangents()};
    if (!mesh_key_ || !mesh_key_->serves(key)) {
        try {
            MeshData data = loadSceneMesh(scene.mesh, preset_dir, paths_.assets_dir, report.warnings, key.tangents,
                                          model_limits_);
            mesh_ = std::make_unique<GpuMesh>(data);
            mesh_key_ = key;
            mesh_path_ = key.resolved_path;
        } catch (const AssetError& e) {
            report.asset_errors.push_back({"mesh.source", e.what()});
        }
    }
    if (programs_.get(variant, &report.shader_errors)) variant_ = variant;
    if (skybox_.ready()) programs_.get(skyboxVariant(), &report.shader_errors);
    if (mesh_ && mesh_->hasLinesOrPoints()) {
        ProgramVariant unlit = variant;
        unlit.kind = ProgramKind::Unlit;
        programs_.get(unlit, &report.shader_errors);
    }
    return report;
}

void Renderer::setUniforms(const CachedProgram& p, const Scene& scene, const FrameInput& frame) const {
    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    const glm::mat4 model = modelMatrix(scene.transform);
    const glm::mat4 view = viewMatrix(scene.camera);
    const glm::mat4 projection = projectionMatrix(scene.camera, aspect);
    const glm::mat3 normal_matrix = normalMatrix(model);
    auto mat4 = [&](const char* n, const glm::mat4& m) { glUniformMatrix4fv(p.location(n), 1, GL_FALSE, glm::value_ptr(m)); };
    auto vec3 = [&](const char* n, const Vec3& v) { glUniform3fv(p.location(n), 1, v.data()); };
    auto f1 = [&](const char* n, float v) { glUniform1f(p.location(n), v); };
    mat4("model", model);
    mat4("view", view);
    mat4("projection", projection);
    glUniformMatrix3fv(p.location("normal_matrix"), 1, GL_FALSE, glm::value_ptr(normal_matrix));
    vec3("camera_position", scene.camera.position);
    f1("camera_near", scene.camera.near);
    f1("camera_far", scene.camera.far);
    vec3("material_color", scene.material.color);
    f1("material_ambient", scene.material.ambient);
    f1("material_diffuse", scene.material.diffuse);
    f1("material_specular", scene.material.specular);
    f1("material_shininess", scene.material.shininess);
    vec3("fog_color", scene.fog.color);
    f1("fog_distance", scene.fog.distance);
    f1("time", float(frame.time_seconds));
    glUniform2f(p.location("resolution"), float(frame.width), float(frame.height));
    f1("model_handedness", glm::determinant(glm::mat3(model)) < 0.0f ? -1.0f : 1.0f);

    // Textures: units as in render/texture_set.h.
    const TextureSettings& ts = scene.texture;
    glUniform2fv(p.location("uv_scale"), 1, ts.uv_scale.data());
    glUniform2fv(p.location("uv_offset"), 1, ts.uv_offset.data());
    glUniform1i(p.location("diffuse_map"), kUnitDiffuse);
    glUniform1i(p.location("normal_map"), kUnitNormal);
    glUniform1i(p.location("height_map"), kUnitHeight);
    glUniform1i(p.location("specular_map"), kUnitSpecular);
    glUniform1i(p.location("environment_map"), kUnitEnvironment);
    glUniform1i(p.location("mip_level_map"), kUnitMipLevels);
    f1("normal_strength", scene.normal_map.strength);
    f1("parallax_height_scale", scene.parallax.height_scale);
    glUniform1i(p.location("parallax_steps"), scene.parallax.steps);
    vec3("environment_color", scene.background.color);
    vec3("background_color", scene.background.color);
    f1("environment_reflect", scene.environment.reflect);
    glUniform2i(p.location("texture_wrap"), int(ts.wrap_s), int(ts.wrap_t));
    glUniform4fv(p.location("texture_border_color"), 1, ts.border_color.data());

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

    // Only enabled lights reach the shader; NUM_LIGHTS is their count.
    std::vector<float> positions, colors, distances;
    for (const Light& l : scene.lights) {
        if (!l.enabled) continue;
        positions.insert(positions.end(), l.position.begin(), l.position.end());
        colors.insert(colors.end(), l.color.begin(), l.color.end());
        distances.push_back(l.attenuation_distance);
    }
    if (!distances.empty()) {
        GLsizei n = GLsizei(distances.size());
        glUniform3fv(p.location("light_position"), n, positions.data());
        glUniform3fv(p.location("light_color"), n, colors.data());
        glUniform1fv(p.location("light_attenuation_distance"), n, distances.data());
    }
}

void Renderer::draw(const Scene& scene, const FrameInput& frame) {
    glViewport(0, 0, frame.width, frame.height);
    const Vec3& bg = scene.background.color;
    glClearColor(bg[0], bg[1], bg[2], 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!mesh_ || !variant_) return;

    // The last good variant: after a failed rebuild the scene may ask for a
    // program that does not exist, and we keep drawing with the old one.
    const CachedProgram* program = programs_.get(variant_.value());
    if (!program) return;
    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    if (skybox_.ready()) {
        if (const CachedProgram* sky = programs_.get(skyboxVariant())) {
            // The sky is directions, not places: a perspective view of them even for an orthographic camera.
            CameraSettings cam = scene.camera;
            cam.projection = Projection::Perspective;
            skybox_.draw(*sky, viewMatrix(scene.camera), projectionMatrix(cam, aspect));
        }
    }
    textures_.bind(scene.texture);
    skybox_.bind();  // environment reflection reads it too
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (scene.shading.cull_backfaces) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glPolygonMode(GL_FRONT_AND_BACK, scene.shading.wireframe ? GL_LINE : GL_FILL);
    glUseProgram(program->id());
    setUniforms(*program, scene, frame);
    mesh_->drawTriangles();

    if (mesh_->hasLinesOrPoints()) {
        ProgramVariant unlit = *variant_;
        unlit.kind = ProgramKind::Unlit;
        if (const CachedProgram* u = programs_.get(unlit)) {
            glUseProgram(u->id());
            setUniforms(*u, scene, frame);
            glPointSize(4.0f);
            mesh_->drawLines();
            mesh_->drawPoints();
        }
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glUseProgram(0);
    glBindVertexArray(0);
    textures_.unbind();
    skybox_.unbind();
}

bool Renderer::reloadChanged(const std::set<std::string>& files) {
    bool any = programs_.rebuildUsing(files) > 0;
    any |= textures_.reloadChanged(files);
    any |= skybox_.reloadChanged(files);
    if (!mesh_path_.empty() && files.count(mesh_path_)) {
        mesh_key_.reset();
        any = true;
    }
    return any;
}

void Renderer::reloadAll() {
    programs_.rebuildAll();
    textures_.reloadAll();
    skybox_.reloadAll();
    mesh_key_.reset();
}

std::set<std::string> Renderer::watchedFiles() const {
    std::set<std::string> files = programs_.files();
    for (const std::string& f : textures_.files()) files.insert(f);
    for (const std::string& f : skybox_.files()) files.insert(f);
    if (!mesh_path_.empty()) files.insert(mesh_path_);
    return files;
}

bool Renderer::animated() {
    if (!variant_) return false;
    const CachedProgram* p = programs_.get(*variant_);
    return p && p->location("time") >= 0;
}

std::vector<CustomUniform> Renderer::customUniforms() {
    if (!variant_ || variant_->kind != ProgramKind::Custom) return {};
    const CachedProgram* p = programs_.get(*variant_);
    return p ? p->custom_uniforms : std::vector<CustomUniform>{};
}

RenderStats Renderer::stats() const {
    RenderStats s;
    if (mesh_) {
        s.triangles = mesh_->triangleCount();
        s.vertices = mesh_->vertexCount();
    }
    if (variant_) s.program = variant_->name();
    return s;
}

}  // namespace sp
