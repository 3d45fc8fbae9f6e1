#version 330 core
// The layer holds premultiplied colour: C = C_ui + (1 - alpha_ui) C_frame,
// which glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA) computes. The layer has
// the framebuffer's size, so each fragment fetches its own texel.
uniform sampler2D ui_layer;

layout(location = 0) out vec4 FragColor;

void main()
{
    FragColor = texelFetch(ui_layer, ivec2(gl_FragCoord.xy), 0);
}
