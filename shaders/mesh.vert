#version 330 core
// Vertex stage of Phong and flat shading: transforms only, lighting happens later.
// p_world = Model p;  n_world = (Model^-1)^T n;  gl_Position = Projection View p_world.
// Texture coordinates: uv' = uv * uv_scale + uv_offset.
// Tangent frame as in the course: T = normalize(Model t.xyz), N = normalize(n_world),
// T = normalize(T - (N.T) N), B = w (N x T) (w: the tangent's handedness, flipped
// when Model mirrors).

#include "instancing.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;
layout(location = 4) in vec3 color;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normal_matrix;    // inverse transpose of the upper 3x3 of model
uniform float model_handedness; // sign of det(Model)
uniform vec2 uv_scale;
uniform vec2 uv_offset;

out vec3 v_world_position;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_color;
out vec3 v_tangent;
out float v_handedness;

#if PROBE > 0
flat out int v_instance;  // the pixel inspector's: which copy of an instanced object
#endif

void main()
{
    vec4 world = model * vec4(position, 1.0) + vec4(instanceOffset(), 0.0);
    v_world_position = world.xyz;
    vec3 n = normalize(normal_matrix * normal);
    vec3 t = normalize(mat3(model) * tangent.xyz);
    v_normal = n;
    v_tangent = normalize(t - dot(t, n) * n);
    v_handedness = tangent.w * model_handedness;
    v_uv = uv * uv_scale + uv_offset;
    v_color = color;
    gl_Position = projection * view * world;
#if PROBE > 0
    v_instance = gl_InstanceID;
#endif
}
