#version 330 core
// Unlit: the line's colour, faded by u_alpha where a surface hides it (the second, depth-test-off pass).
in vec3 v_color;
uniform float u_alpha;
out vec4 FragColor;

void main()
{
    FragColor = vec4(v_color, u_alpha);
}
