#version 330 core
// Gouraud shading: the interpolated per-vertex colour; toon and fog per fragment.
#include "lighting.glsl"
#include "surface.glsl"

in vec3 v_world_position;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_lit_color;

layout(location = 0) out vec4 FragColor;

void main()
{
#if DEBUG_VIEW != 0
    FragColor = vec4(debugColor(normalize(v_normal), v_uv, v_world_position), 1.0);
#else
    FragColor = vec4(finishColor(v_lit_color, v_world_position), 1.0);
#endif
}
