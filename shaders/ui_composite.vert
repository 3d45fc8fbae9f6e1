#version 330 core
// Composites the cached Dear ImGui layer (app/window/ui_layer.h): one quad per
// panel rectangle, in framebuffer pixels.
layout(location = 0) in vec2 pixel;

uniform vec2 framebuffer_size;

out vec2 v_uv;

void main()
{
    v_uv = pixel / framebuffer_size;
    gl_Position = vec4(2.0 * v_uv - 1.0, 0.0, 1.0);
}
