#version 330 core
// Phong shading: the normal is interpolated, the lighting is per fragment.
// With textures: parallax moves the texture coordinates, the normal map
// replaces the normal, the diffuse map gives C_o, the specular map scales alpha_s.
#include "lighting.glsl"
#include "textures.glsl"
#include "surface.glsl"
#include "probe.glsl"

in vec3 v_world_position;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_color;
in vec3 v_tangent;
in float v_handedness;
#if PROBE > 0
flat in int v_instance;
#endif

uniform vec3 material_color;  // C_o

layout(location = 0) out vec4 FragColor;

void main()
{
    vec3 n = normalize(v_normal);  // interpolation shortens normals
    vec3 n_interp = n;
    vec2 uv = v_uv;
    mat3 tbn = tangentFrame(n, normalize(v_tangent), v_handedness >= 0.0 ? 1.0 : -1.0);
#if PARALLAX_MODE != PARALLAX_MODE_OFF
    // TBN is orthonormal: its transpose takes world vectors into tangent space.
    uv = parallaxUv(uv, normalize(transpose(tbn) * (camera_position - v_world_position)));
#endif
#if NORMAL_MAPPING
    n = mappedNormal(uv, tbn);
#endif
#if DEBUG_VIEW != DEBUG_VIEW_SHADED && !DEBUG_TERM_VIEW
    FragColor = vec4(debugColor(n, uv, v_world_position, tbn[0]), 1.0);
#else
#if USE_VERTEX_COLOR
    vec3 c_o = surfaceColor(uv, v_color);
#else
    vec3 c_o = surfaceColor(uv, material_color);
#endif
    LightTerms lit = phongTerms(v_world_position, n, material_specular * specularScale(uv));
    FragColor = vec4(shadedColor(lit.ambient_diffuse * c_o + lit.specular, n, v_world_position), 1.0);
#endif
    FragColor = faceColor(FragColor);
#if USE_VERTEX_COLOR
    PROBE_WRITE(v_world_position, n_interp, n, v_uv, uv, v_color, tbn[0], v_handedness >= 0.0 ? 1.0 : -1.0, v_instance);
#else
    PROBE_WRITE(v_world_position, n_interp, n, v_uv, uv, material_color, tbn[0], v_handedness >= 0.0 ? 1.0 : -1.0, v_instance);
#endif
}
