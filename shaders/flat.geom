#version 330 core
// Flat shading: one colour per triangle, lit once at its centroid with its
// geometric normal n = normalize((p1 - p0) x (p2 - p0)). The texture colour
// and specular map still vary per fragment (lighting.glsl's split terms).
#include "lighting.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 v_world_position[];
in vec3 v_normal[];
in vec2 v_uv[];
in vec3 v_color[];
in vec3 v_tangent[];
#if PROBE > 0
flat in int v_instance[];
flat out int g_instance;
#endif

uniform vec3 material_color;  // C_o

out vec3 g_world_position;
out vec2 g_uv;
out vec3 g_tangent;
flat out vec3 g_normal;
flat out vec3 g_ambient_diffuse;  // already times the material or vertex colour
flat out vec3 g_specular;

void main()
{
    vec3 p0 = v_world_position[0], p1 = v_world_position[1], p2 = v_world_position[2];
    vec3 n = normalize(cross(p1 - p0, p2 - p0));
    // A mirroring model matrix flips the winding; the vertex normals say which side is out.
    if (dot(n, v_normal[0] + v_normal[1] + v_normal[2]) < 0.0)
        n = -n;
    vec3 center = (p0 + p1 + p2) / 3.0;
#if USE_VERTEX_COLOR
    vec3 c_o = (v_color[0] + v_color[1] + v_color[2]) / 3.0;
#else
    vec3 c_o = material_color;
#endif
    LightTerms lit = phongTerms(center, n, material_specular);
    for (int i = 0; i < 3; ++i) {
        g_world_position = v_world_position[i];
        g_uv = v_uv[i];
        g_tangent = v_tangent[i];
        g_normal = n;
        g_ambient_diffuse = lit.ambient_diffuse * c_o;
        g_specular = lit.specular;
        gl_Position = gl_in[i].gl_Position;
#if PROBE > 0
        gl_PrimitiveID = gl_PrimitiveIDIn;  // the pixel inspector's triangle number
        g_instance = v_instance[0];
#endif
        EmitVertex();
    }
    EndPrimitive();
}
