// The uniforms the renderer sets, one row each: name, GLSL type, meaning, which pass sets it, and
// how its value comes from the scene. The table drives everything that names a uniform:
//  - setObjectUniforms (render/object_uniforms.h) sets every row of the draw (UniformPass::Draw) from its `set` function;
//  - each program resolves the rows' locations once, when it is linked (CachedProgram), into an
//    array indexed by UniformId: no lookup by name per draw;
//  - the check that keeps a custom shader's own uniforms apart from the renderer's (isRendererUniform);
//  - the uniform table of docs/custom_shaders.md (uniformReferenceMarkdown, checked by a unit test).
// A uniform the renderer starts to set is one row here, plus the GLSL that reads it.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include "scene/file_material.h"
#include "scene/scene.h"

namespace sp {

enum class UniformId : int {
    Model, View, Projection, NormalMatrix, CameraPosition, CameraNear, CameraFar, Time, Resolution,
    MaterialColor, MaterialAmbient, MaterialDiffuse, MaterialSpecular, MaterialShininess,
    LightPosition, LightColor, LightAttenuationDistance, FogColor, FogDistance, ModelHandedness,
    InstanceCount, InstanceSpacing, UvScale, UvOffset,
    DiffuseMap, NormalMap, HeightMap, SpecularMap, EnvironmentMap, MipLevelMap,
    NormalStrength, ParallaxHeightScale, ParallaxSteps, EnvironmentColor, BackgroundColor, EnvironmentReflect,
    TextureWrap, TextureBorderColor, BackfaceColor,
    PickId, ProbeObject, ProbePart, NormalLineLength, SkyboxInverseViewProjection, GizmoViewProjection, GizmoAlpha,
    Count
};
inline constexpr size_t kUniformCount = size_t(UniformId::Count);

// Which pass sets a uniform: every draw of an object, or one of the renderer's own passes.
enum class UniformPass { Draw, Picking, Probe, NormalLines, Skybox, Gizmos };

// What a draw's uniforms are computed from, once per draw.
struct UniformInputs {
    const Scene* scene = nullptr;
    const SceneObject* object = nullptr;
    const MaterialSettings* material = nullptr;   // the object's, or a model part's surface
    const TextureSettings* texture = nullptr;
    const NormalMapSettings* normal_map = nullptr;
    int width = 1, height = 1;                    // the frame's viewport
    double time_seconds = 0.0;
    glm::mat4 model{1.0f}, view{1.0f}, projection{1.0f};
    glm::mat3 normal_matrix{1.0f};
    std::vector<float> light_positions, light_colors, light_distances;  // the enabled lights, in order
};

// The inputs of one object's draw: the matrices of geometry/transforms.h, the enabled lights, and the
// surface (a model part's material and textures) when one is given.
UniformInputs uniformInputs(const Scene& scene, const SceneObject& object, int width, int height, double time_seconds,
                            const Surface* surface = nullptr);

struct UniformRow {
    UniformId id;
    const char* name;       // in the GLSL
    const char* glsl_type;  // as declared ("vec3", "vec3[NUM_LIGHTS]", "sampler2D")
    const char* meaning;    // in the course's notation; docs/custom_shaders.md shows it
    UniformPass pass;
    void (*set)(GLint location, const UniformInputs& in);  // Draw rows; null for the passes that set their own
    bool custom_only = false;  // set for custom shaders: no built-in shader reads it
};

const std::array<UniformRow, kUniformCount>& uniformTable();
const UniformRow& uniformRow(UniformId id);

// Whether a uniform of that name is the renderer's (any row): a custom shader's other uniforms get widgets.
bool isRendererUniform(std::string_view name);

using UniformLocations = std::array<GLint, kUniformCount>;
// Every row's location in `program` (-1 for those it does not use): once, after linking.
UniformLocations resolveUniformLocations(GLuint program);
// Sets every Draw row the program uses.
void setDrawUniforms(const UniformLocations& locations, const UniformInputs& in);

// The table of docs/custom_shaders.md: one Markdown row per uniform.
std::string uniformReferenceMarkdown();

}  // namespace sp
