#version 330 core
// [debug] normal_lines: each vertex's normal as a segment from p to
// p + L n in world space (L = normal_line_length, n = the unit world normal
// mesh.vert computed: normalize(normal_matrix * normal)), coloured like the
// normals debug view, 0.5 n + 0.5. The mesh is drawn as GL_POINTS, one per vertex.
layout(points) in;
layout(line_strip, max_vertices = 2) out;

in vec3 v_world_position[];
in vec3 v_normal[];

uniform mat4 view;
uniform mat4 projection;
uniform float normal_line_length;

out vec3 g_color;

void main()
{
    vec3 p = v_world_position[0];
    vec3 n = normalize(v_normal[0]);
    g_color = 0.5 * n + 0.5;
    gl_Position = projection * view * vec4(p, 1.0);
    EmitVertex();
    gl_Position = projection * view * vec4(p + normal_line_length * n, 1.0);
    EmitVertex();
    EndPrimitive();
}
