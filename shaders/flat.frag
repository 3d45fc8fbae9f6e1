#version 330 core
// Flat shading: the triangle's one colour; toon and fog per fragment.
#include "lighting.glsl"
#include "surface.glsl"

in vec3 g_world_position;
in vec2 g_uv;
flat in vec3 g_normal;
flat in vec3 g_lit_color;

layout(location = 0) out vec4 FragColor;

void main()
{
#if DEBUG_VIEW != 0
    FragColor = vec4(debugColor(g_normal, g_uv, g_world_position), 1.0);
#else
    FragColor = vec4(finishColor(g_lit_color, g_world_position), 1.0);
#endif
}
