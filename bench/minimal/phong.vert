#version 330 core
// The baseline's vertex stage, as one would write it by hand for Phong shading.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normal_matrix;
out vec3 v_world_position;
out vec3 v_normal;
void main()
{
    vec4 world = model * vec4(position, 1.0);
    v_world_position = world.xyz;
    v_normal = normal_matrix * normal;
    gl_Position = projection * view * world;
}
