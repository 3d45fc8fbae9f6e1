#version 330 core
// Flat shading: the triangle's one lighting, times this fragment's texture
// colour and specular map; toon and fog per fragment.
#include "lighting.glsl"
#include "textures.glsl"
#include "surface.glsl"
#include "probe.glsl"

in vec3 g_world_position;
in vec2 g_uv;
in vec3 g_tangent;
flat in vec3 g_normal;
flat in vec3 g_ambient_diffuse;
flat in vec3 g_specular;
#if PROBE > 0
flat in int g_instance;
#endif

layout(location = 0) out vec4 FragColor;

void main()
{
#if DEBUG_VIEW != DEBUG_VIEW_SHADED && !DEBUG_TERM_VIEW
    FragColor = vec4(debugColor(g_normal, g_uv, g_world_position, normalize(g_tangent)), 1.0);
#else
    vec3 c = surfaceColor(g_uv, g_ambient_diffuse) + specularScale(g_uv) * g_specular;
    FragColor = vec4(shadedColor(c, g_normal, g_world_position), 1.0);
#endif
    FragColor = faceColor(FragColor);
    PROBE_WRITE(g_world_position, g_normal, g_normal, g_uv, g_uv, vec3(1.0), normalize(g_tangent), 1.0, g_instance);
}
