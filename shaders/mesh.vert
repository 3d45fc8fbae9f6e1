#version 330 core
// Vertex stage of Phong and flat shading: transforms only, lighting happens later.
// p_world = Model p;  n_world = (Model^-1)^T n;  gl_Position = Projection View p_world.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 4) in vec3 color;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normal_matrix;  // inverse transpose of the upper 3x3 of model

out vec3 v_world_position;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_color;

void main()
{
    vec4 world = model * vec4(position, 1.0);
    v_world_position = world.xyz;
    v_normal = normal_matrix * normal;
    v_uv = uv;
    v_color = color;
    gl_Position = projection * view * world;
}
