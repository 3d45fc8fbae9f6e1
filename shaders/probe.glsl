// The pixel inspector's probe (render/renderer_probe.cpp, inspect/fragment_inspector.h).
//
// Compiled only into the probe variants (PROBE 1 and 2): the normal variants
// have no extra outputs. The probe draws the scene into a 2x2 target placed
// over the clicked pixel; each pass writes, beside the colour, seven RGBA32F
// outputs with the fragment's quantities, from which the CPU evaluates the
// course's formulas again, term by term. Needs lighting.glsl and textures.glsl.
#if PROBE > 0
uniform float probe_object;  // the object's index in the scene
uniform float probe_part;    // the part (one material of a model file) of that object, else 0

layout(location = 1) out vec4 probe1;
layout(location = 2) out vec4 probe2;
layout(location = 3) out vec4 probe3;
layout(location = 4) out vec4 probe4;
layout(location = 5) out vec4 probe5;
layout(location = 6) out vec4 probe6;
layout(location = 7) out vec4 probe7;

// p: world position; n_interp: the interpolated normal (the face's for flat), n: after normal
// mapping; uv_in: interpolated uv (after uv_scale/uv_offset), uv: after parallax; base: C_o before
// the texture (material or vertex colour; Gouraud and flat: unused); t, w: tangent frame.
void probeWrite(vec3 p, vec3 n_interp, vec3 n, vec2 uv_in, vec2 uv, vec3 base, vec3 t, float w, int instance)
{
#if PROBE == 1
#if HAS_DIFFUSE_MAP
    vec3 texel = texture(diffuse_map, uv).rgb;
#else
    vec3 texel = vec3(1.0);
#endif
    probe1 = vec4(p, gl_FragCoord.z);
    probe2 = vec4(n_interp, float(gl_PrimitiveID));
    probe3 = vec4(n, float(instance));
    probe4 = vec4(uv_in, uv);
    probe5 = vec4(texel, specularScale(uv));
    probe6 = vec4(base, gl_FrontFacing ? 1.0 : -1.0);
    probe7 = vec4(dFdx(uv), dFdy(uv));
#else
#if ENVIRONMENT == ENVIRONMENT_SKYBOX
    vec3 sky = texture(environment_map, reflect(-normalize(camera_position - p), n)).rgb;
#elif ENVIRONMENT == ENVIRONMENT_BACKGROUND
    vec3 sky = environment_color;
#else
    vec3 sky = vec3(0.0);
#endif
#if NORMAL_MAPPING
    vec3 normal_texel = texture(normal_map, uv).xyz;
#else
    vec3 normal_texel = vec3(0.5, 0.5, 1.0);
#endif
#if PARALLAX_MODE != PARALLAX_MODE_OFF
    float height = texture(height_map, uv_in).r;
#else
    float height = 0.0;
#endif
    probe1 = vec4(sky, 1.0);
    probe2 = vec4(normal_texel, height);
    probe3 = vec4(t, w);
    probe4 = vec4(gl_FragCoord.xy, probe_object, probe_part);
    probe5 = vec4(0.0);
    probe6 = vec4(0.0);
    probe7 = vec4(0.0);
#endif
}
#define PROBE_WRITE(p, n_interp, n, uv_in, uv, base, t, w, instance) probeWrite(p, n_interp, n, uv_in, uv, base, t, w, instance)
#else
#define PROBE_WRITE(p, n_interp, n, uv_in, uv, base, t, w, instance)
#endif
