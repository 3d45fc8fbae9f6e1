#version 330 core
// The baseline's fragment stage: the Phong model of shaders/lighting.glsl for one light.
in vec3 v_world_position;
in vec3 v_normal;
uniform vec3 camera_position;
uniform vec3 light_position;
uniform vec3 light_color;
uniform vec3 material_color;
uniform vec4 material;  // alpha_a, alpha_d, alpha_s, s_exp
layout(location = 0) out vec4 FragColor;
void main()
{
    vec3 n = normalize(v_normal);
    vec3 p = v_world_position;
    vec3 u_v = normalize(camera_position - p);
    vec3 u_l = normalize(light_position - p);
    vec3 u_r = reflect(-u_l, n);
    vec3 c = material.x * light_color * material_color
           + material.y * max(dot(n, u_l), 0.0) * light_color * material_color
           + material.z * pow(max(dot(u_r, u_v), 0.0), material.w) * light_color;
    FragColor = vec4(c, 1.0);
}
