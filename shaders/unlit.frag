#version 330 core
// Lines and points of a model file have no surface to light: C = C_o, then fog.
#include "lighting.glsl"
#include "surface.glsl"

in vec3 v_world_position;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_color;

uniform vec3 material_color;  // C_o

layout(location = 0) out vec4 FragColor;

void main()
{
#if USE_VERTEX_COLOR
    vec3 c_o = v_color;
#else
    vec3 c_o = material_color;
#endif
    FragColor = vec4(fog(c_o, v_world_position), 1.0);
}
