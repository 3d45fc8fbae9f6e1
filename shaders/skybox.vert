#version 330 core
// The skybox: one triangle that covers the screen (corners (-1,-1), (3,-1),
// (-1,3) in NDC, made from gl_VertexID), at the far plane.
out vec2 v_ndc;

void main()
{
    vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    v_ndc = p;
    gl_Position = vec4(p, 1.0, 1.0);
}
