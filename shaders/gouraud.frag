#version 330 core
// Gouraud shading: the interpolated per-vertex terms, times the texture
// colour and specular map of this fragment; toon and fog per fragment.
#include "lighting.glsl"
#include "textures.glsl"
#include "surface.glsl"
#include "probe.glsl"

in vec3 v_world_position;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_tangent;
in vec3 v_ambient_diffuse;
in vec3 v_specular;
#if PROBE > 0
flat in int v_instance;
#endif

layout(location = 0) out vec4 FragColor;

void main()
{
#if DEBUG_VIEW != DEBUG_VIEW_SHADED && !DEBUG_TERM_VIEW
    FragColor = vec4(debugColor(normalize(v_normal), v_uv, v_world_position, normalize(v_tangent)), 1.0);
#else
    vec3 c = surfaceColor(v_uv, v_ambient_diffuse) + specularScale(v_uv) * v_specular;
    FragColor = vec4(shadedColor(c, normalize(v_normal), v_world_position), 1.0);
#endif
    FragColor = faceColor(FragColor);
    PROBE_WRITE(v_world_position, normalize(v_normal), normalize(v_normal), v_uv, v_uv, vec3(1.0), normalize(v_tangent), 1.0, v_instance);
}
