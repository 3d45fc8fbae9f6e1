#include "render/uniform_table.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "geometry/transforms.h"
#include "render/texture_set.h"

namespace sp {

namespace {

using In = UniformInputs;

void setMat4(GLint l, const glm::mat4& m) { glUniformMatrix4fv(l, 1, GL_FALSE, glm::value_ptr(m)); }
void setVec3(GLint l, const Vec3& v) { glUniform3fv(l, 1, v.data()); }

// Sorted as uniformTable() lists them: the index of a row is its UniformId (checked below).
constexpr std::array<UniformRow, kUniformCount> kRows = {{
    {UniformId::Model, "model", "mat4", "Model = T R S, the object's transform (geometry/transforms.h)", UniformPass::Draw,
     [](GLint l, const In& in) { setMat4(l, in.model); }},
    {UniformId::View, "view", "mat4", "View = look-at(camera.position, camera.target, camera.up)", UniformPass::Draw,
     [](GLint l, const In& in) { setMat4(l, in.view); }},
    {UniformId::Projection, "projection", "mat4",
     "Projection: perspective(fov_y, width / height, near, far), or orthographic of ortho_height", UniformPass::Draw,
     [](GLint l, const In& in) { setMat4(l, in.projection); }},
    {UniformId::NormalMatrix, "normal_matrix", "mat3", "the inverse transpose of the upper 3x3 of model", UniformPass::Draw,
     [](GLint l, const In& in) { glUniformMatrix3fv(l, 1, GL_FALSE, glm::value_ptr(in.normal_matrix)); }},
    {UniformId::CameraPosition, "camera_position", "vec3", "p_eye, world space", UniformPass::Draw,
     [](GLint l, const In& in) { setVec3(l, in.scene->camera.position); }},
    {UniformId::CameraNear, "camera_near", "float", "the near clip plane", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, in.scene->camera.near); }},
    {UniformId::CameraFar, "camera_far", "float", "the far clip plane", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, in.scene->camera.far); }},
    {UniformId::Time, "time", "float",
     "seconds: the window's playback clock; headless, frame k of an [animation] is at k / fps", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, float(in.time_seconds)); }, true},
    {UniformId::Resolution, "resolution", "vec2", "the frame's size in pixels", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform2f(l, float(in.width), float(in.height)); }, true},
    {UniformId::MaterialColor, "material_color", "vec3", "C_o", UniformPass::Draw,
     [](GLint l, const In& in) { setVec3(l, in.material->color); }},
    {UniformId::MaterialAmbient, "material_ambient", "float", "alpha_a", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, in.material->ambient); }},
    {UniformId::MaterialDiffuse, "material_diffuse", "float", "alpha_d", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, in.material->diffuse); }},
    {UniformId::MaterialSpecular, "material_specular", "float", "alpha_s", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, in.material->specular); }},
    {UniformId::MaterialShininess, "material_shininess", "float", "s, the specular exponent", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, in.material->shininess); }},
    {UniformId::LightPosition, "light_position", "vec3[NUM_LIGHTS]", "p_l of each enabled light, world space",
     UniformPass::Draw,
     [](GLint l, const In& in) {
         if (!in.light_distances.empty()) glUniform3fv(l, GLsizei(in.light_distances.size()), in.light_positions.data());
     }},
    {UniformId::LightColor, "light_color", "vec3[NUM_LIGHTS]", "C_l of each enabled light", UniformPass::Draw,
     [](GLint l, const In& in) {
         if (!in.light_distances.empty()) glUniform3fv(l, GLsizei(in.light_distances.size()), in.light_colors.data());
     }},
    {UniformId::LightAttenuationDistance, "light_attenuation_distance", "float[NUM_LIGHTS]",
     "d_att of each enabled light: attenuation 1 - min(d / d_att, 1); 0 for none", UniformPass::Draw,
     [](GLint l, const In& in) {
         if (!in.light_distances.empty()) glUniform1fv(l, GLsizei(in.light_distances.size()), in.light_distances.data());
     }},
    {UniformId::FogColor, "fog_color", "vec3", "C_fog", UniformPass::Draw,
     [](GLint l, const In& in) { setVec3(l, in.scene->fog.color); }},
    {UniformId::FogDistance, "fog_distance", "float", "d_fog", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, in.scene->fog.distance); }},
    {UniformId::ModelHandedness, "model_handedness", "float", "the sign of det(Model): B flips where the model mirrors",
     UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, glm::determinant(glm::mat3(in.model)) < 0.0f ? -1.0f : 1.0f); }},
    {UniformId::InstanceCount, "instance_count", "ivec3",
     "[objects.instances] count: copy gl_InstanceID sits at cell (i mod nx, (i / nx) mod ny, i / (nx ny)); "
     "`#include \"instancing.glsl\"` and add `instanceOffset()` to the world position to place copies",
     UniformPass::Draw,
     [](GLint l, const In& in) {
         const auto& c = in.object->instances.count;
         glUniform3i(l, c[0], c[1], c[2]);
     }},
    {UniformId::InstanceSpacing, "instance_spacing", "vec3", "[objects.instances] spacing: the offset ((cell) - (count - 1) / 2) * spacing",
     UniformPass::Draw, [](GLint l, const In& in) { setVec3(l, in.object->instances.spacing); }},
    {UniformId::UvScale, "uv_scale", "vec2", "uv' = uv * uv_scale + uv_offset", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform2fv(l, 1, in.texture->uv_scale.data()); }},
    {UniformId::UvOffset, "uv_offset", "vec2", "uv' = uv * uv_scale + uv_offset", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform2fv(l, 1, in.texture->uv_offset.data()); }},
    {UniformId::DiffuseMap, "diffuse_map", "sampler2D", "unit 0, with the [texture] sampler state", UniformPass::Draw,
     [](GLint l, const In&) { glUniform1i(l, kUnitDiffuse); }},
    {UniformId::NormalMap, "normal_map", "sampler2D", "unit 1", UniformPass::Draw,
     [](GLint l, const In&) { glUniform1i(l, kUnitNormal); }},
    {UniformId::HeightMap, "height_map", "sampler2D", "unit 2", UniformPass::Draw,
     [](GLint l, const In&) { glUniform1i(l, kUnitHeight); }},
    {UniformId::SpecularMap, "specular_map", "sampler2D", "unit 3", UniformPass::Draw,
     [](GLint l, const In&) { glUniform1i(l, kUnitSpecular); }},
    {UniformId::EnvironmentMap, "environment_map", "samplerCube", "unit 4: the skybox", UniformPass::Draw,
     [](GLint l, const In&) { glUniform1i(l, kUnitEnvironment); }},
    {UniformId::MipLevelMap, "mip_level_map", "sampler2D", "unit 5: the mip_levels debug view's colour per level",
     UniformPass::Draw, [](GLint l, const In&) { glUniform1i(l, kUnitMipLevels); }},
    {UniformId::NormalStrength, "normal_strength", "float", "[normal_map] strength", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1f(l, in.normal_map->strength); }},
    {UniformId::ParallaxHeightScale, "parallax_height_scale", "float", "[parallax] height_scale: s in uv + h s V.xy / V.z",
     UniformPass::Draw, [](GLint l, const In& in) { glUniform1f(l, in.object->parallax.height_scale); }},
    {UniformId::ParallaxSteps, "parallax_steps", "int", "[parallax] steps", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform1i(l, in.object->parallax.steps); }},
    {UniformId::EnvironmentColor, "environment_color", "vec3", "sky(R) without a skybox: the background colour",
     UniformPass::Draw, [](GLint l, const In& in) { setVec3(l, in.scene->background.color); }},
    {UniformId::BackgroundColor, "background_color", "vec3", "the background colour", UniformPass::Draw,
     [](GLint l, const In& in) { setVec3(l, in.scene->background.color); }, true},
    {UniformId::EnvironmentReflect, "environment_reflect", "float", "[environment] reflect: k in (1 - k) C + k sky(R)",
     UniformPass::Draw, [](GLint l, const In& in) { glUniform1f(l, in.scene->environment.reflect); }},
    {UniformId::TextureWrap, "texture_wrap", "ivec2", "[texture] wrap_s and wrap_t, compared with WRAP_MODE_* defines",
     UniformPass::Draw, [](GLint l, const In& in) { glUniform2i(l, int(in.texture->wrap_s), int(in.texture->wrap_t)); }},
    {UniformId::TextureBorderColor, "texture_border_color", "vec4", "[texture] border_color", UniformPass::Draw,
     [](GLint l, const In& in) { glUniform4fv(l, 1, in.texture->border_color.data()); }},
    {UniformId::BackfaceColor, "backface_color", "vec3", "[debug] backface_color", UniformPass::Draw,
     [](GLint l, const In& in) { setVec3(l, in.scene->debug.backface_color); }},
    {UniformId::PickId, "pick_id", "uint", "the picking pass: the object's index + 1 (light markers 0x10000 + light + 1)",
     UniformPass::Picking, nullptr},
    {UniformId::ProbeObject, "probe_object", "float", "the pixel inspector's pass: the object's index in the scene",
     UniformPass::Probe, nullptr},
    {UniformId::ProbePart, "probe_part", "float", "the pixel inspector's pass: the model part (one material of a file)",
     UniformPass::Probe, nullptr},
    {UniformId::NormalLineLength, "normal_line_length", "float", "the normal-lines pass: L in p + L n ([debug] normal_lines)",
     UniformPass::NormalLines, nullptr},
    {UniformId::SkyboxInverseViewProjection, "inverse_view_projection", "mat4",
     "the skybox pass: (P R)^-1 with R the rotation of the view only: each pixel's direction d", UniformPass::Skybox, nullptr},
    {UniformId::GizmoViewProjection, "u_view_projection", "mat4", "the gizmos' pass: P V", UniformPass::Gizmos, nullptr},
    {UniformId::GizmoAlpha, "u_alpha", "float", "the gizmos' pass: 0.3 where a line is behind a surface, else 1",
     UniformPass::Gizmos, nullptr},
}};

constexpr bool rowsInOrder() {
    for (size_t i = 0; i < kRows.size(); ++i)
        if (size_t(kRows[i].id) != i) return false;
    return true;
}
static_assert(rowsInOrder(), "kRows must list the uniforms in UniformId's order");

const char* passText(UniformPass p) {
    switch (p) {
        case UniformPass::Draw: return "every draw";
        case UniformPass::Picking: return "picking";
        case UniformPass::Probe: return "the probe";
        case UniformPass::NormalLines: return "normal lines";
        case UniformPass::Skybox: return "the skybox";
        case UniformPass::Gizmos: return "gizmos";
    }
    return "";
}

}  // namespace

UniformInputs uniformInputs(const Scene& scene, const SceneObject& object, int width, int height, double time_seconds,
                            const Surface* surface) {
    UniformInputs in;
    in.scene = &scene;
    in.object = &object;
    in.material = surface ? &surface->material : &object.material;
    in.texture = surface ? &surface->texture : &object.texture;
    in.normal_map = surface ? &surface->normal_map : &object.normal_map;
    in.width = width;
    in.height = height;
    in.time_seconds = time_seconds;
    in.model = modelMatrix(object.transform);
    in.view = viewMatrix(scene.camera);
    in.projection = projectionMatrix(scene.camera, float(width) / float(std::max(height, 1)));
    in.normal_matrix = normalMatrix(in.model);
    // Only enabled lights reach the shader; NUM_LIGHTS is their count.
    for (const Light& l : scene.lights) {
        if (!l.enabled) continue;
        in.light_positions.insert(in.light_positions.end(), l.position.begin(), l.position.end());
        in.light_colors.insert(in.light_colors.end(), l.color.begin(), l.color.end());
        in.light_distances.push_back(l.attenuation_distance);
    }
    return in;
}

const std::array<UniformRow, kUniformCount>& uniformTable() { return kRows; }
const UniformRow& uniformRow(UniformId id) { return kRows[size_t(id)]; }

bool isRendererUniform(std::string_view name) {
    for (const UniformRow& r : kRows)
        if (name == r.name) return true;
    return false;
}

UniformLocations resolveUniformLocations(GLuint program) {
    UniformLocations out;
    for (const UniformRow& r : kRows) out[size_t(r.id)] = glGetUniformLocation(program, r.name);
    return out;
}

void setDrawUniforms(const UniformLocations& locations, const UniformInputs& in) {
    for (const UniformRow& r : kRows)
        if (r.set && locations[size_t(r.id)] >= 0) r.set(locations[size_t(r.id)], in);
}

std::string uniformReferenceMarkdown() {
    std::string out = "| name | type | meaning | set by |\n| --- | --- | --- | --- |\n";
    for (const UniformRow& r : kRows)
        out += std::string("| `") + r.name + "` | " + r.glsl_type + " | " + r.meaning + " | " + passText(r.pass) +
               (r.custom_only ? " (for custom shaders)" : "") + " |\n";
    return out;
}

}  // namespace sp
