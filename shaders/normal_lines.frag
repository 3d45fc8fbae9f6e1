#version 330 core
// The normal segments of [debug] normal_lines: C = 0.5 n + 0.5, unlit.
in vec3 g_color;

layout(location = 0) out vec4 FragColor;

void main()
{
    FragColor = vec4(g_color, 1.0);
}
