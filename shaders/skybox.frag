#version 330 core
// The sky seen through this pixel: the direction d = (P R)^-1 (x_ndc, y_ndc, 1, 1)
// with R the rotation of the view matrix only, so the sky never moves with the camera's position.
in vec2 v_ndc;

uniform mat4 inverse_view_projection;
uniform samplerCube environment_map;

layout(location = 0) out vec4 FragColor;

void main()
{
    vec4 far_point = inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
    FragColor = vec4(texture(environment_map, normalize(far_point.xyz / far_point.w)).rgb, 1.0);
}
