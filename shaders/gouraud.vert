#version 330 core
// Gouraud shading: the lighting is computed per vertex, here, and the colour
// is interpolated across the triangle. A highlight between vertices is missed.
// The terms are kept apart (lighting.glsl: C = ambient_diffuse C_o + specular)
// so that the fragment stage can bring in the texture colour and specular map.
#include "lighting.glsl"
#include "instancing.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;
layout(location = 4) in vec3 color;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normal_matrix;  // inverse transpose of the upper 3x3 of model
uniform vec3 material_color; // C_o
uniform vec2 uv_scale;
uniform vec2 uv_offset;

out vec3 v_world_position;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_tangent;
out vec3 v_ambient_diffuse;  // already times the material or vertex colour
out vec3 v_specular;

#if PROBE > 0
flat out int v_instance;  // the pixel inspector's: which copy of an instanced object
#endif

void main()
{
    vec4 world = model * vec4(position, 1.0) + vec4(instanceOffset(), 0.0);
    vec3 n = normalize(normal_matrix * normal);
#if USE_VERTEX_COLOR
    vec3 c_o = color;
#else
    vec3 c_o = material_color;
#endif
    LightTerms lit = phongTerms(world.xyz, n, material_specular);
    v_ambient_diffuse = lit.ambient_diffuse * c_o;
    v_specular = lit.specular;
    v_world_position = world.xyz;
    v_normal = n;
    v_tangent = normalize(mat3(model) * tangent.xyz);
    v_uv = uv * uv_scale + uv_offset;
    gl_Position = projection * view * world;
#if PROBE > 0
    v_instance = gl_InstanceID;
#endif
}
