#version 330 core
// A custom fragment shader: the built-in Phong model (found in the shader
// folder) on a surface colour striped along u.
#include "lighting.glsl"

in vec3 v_world_position;
in vec3 v_normal;
in vec2 v_uv;

uniform vec3 tint;      // ui: 0 1 0.2 0.6 0.9 color
uniform float stripes;  // ui: 1 40 10
uniform bool show_stripes; // ui: 0 1 1

layout(location = 0) out vec4 FragColor;

void main()
{
    vec3 n = normalize(v_normal);
    float band = show_stripes ? step(0.5, fract(v_uv.x * stripes)) : 1.0;
    vec3 c_o = mix(vec3(0.9), tint, band);
    FragColor = vec4(phongIllumination(v_world_position, n, c_o), 1.0);
}
