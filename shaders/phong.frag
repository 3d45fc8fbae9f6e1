#version 330 core
// Phong shading: the normal is interpolated, the lighting is per fragment.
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
    vec3 n = normalize(v_normal);  // interpolation shortens normals
#if DEBUG_VIEW != 0
    FragColor = vec4(debugColor(n, v_uv, v_world_position), 1.0);
#else
#if USE_VERTEX_COLOR
    vec3 c_o = v_color;
#else
    vec3 c_o = material_color;
#endif
    FragColor = vec4(finishColor(phongIllumination(v_world_position, n, c_o), v_world_position), 1.0);
#endif
}
