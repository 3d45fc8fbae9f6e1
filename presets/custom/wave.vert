#version 330 core
// A custom vertex shader: the surface ripples along y with time.
//   p' = p + n * amplitude * sin(frequency * p.y - 2 pi time)
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normal_matrix;
uniform float time;

uniform float amplitude; // ui: 0 0.3 0.08
uniform float frequency; // ui: 0 30 12

out vec3 v_world_position;
out vec3 v_normal;
out vec2 v_uv;

void main()
{
    vec3 p = position + normal * amplitude * sin(frequency * position.y - 6.2831853 * time);
    vec4 world = model * vec4(p, 1.0);
    v_world_position = world.xyz;
    v_normal = normal_matrix * normal;
    v_uv = uv;
    gl_Position = projection * view * world;
}
