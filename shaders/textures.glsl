// Texturing: surface colour, specular map, tangent frame, normal mapping,
// parallax and environment reflection. Specialized by
//   HAS_DIFFUSE_MAP, HAS_SPECULAR_MAP      (0/1)
//   NORMAL_MAPPING                         (0/1)
//   PARALLAX_MODE  PARALLAX_MODE_OFF, _OFFSET, _STEEP, _OCCLUSION (parallax.mode)
//   ENVIRONMENT    ENVIRONMENT_NONE, _BACKGROUND (its colour), _SKYBOX (the cube map)
// Texture units: 0 diffuse, 1 normal, 2 height, 3 specular, 4 environment, 5 mip levels.
// Needs lighting.glsl (camera_position) first.
#define TEXTURES_INCLUDED 1  // surface.glsl's shadedColor uses environment()

uniform sampler2D diffuse_map;
uniform sampler2D normal_map;
uniform sampler2D height_map;
uniform sampler2D specular_map;
uniform samplerCube environment_map;
uniform float normal_strength;        // scales the map normal's tangent-space x and y
uniform float parallax_height_scale;  // s
// The layer count is a uniform, not a #define like the other choices: with a
// constant bound Mesa unrolls the march (up to 32 layers) and then runs every
// layer, where a loop can stop at the first hit. Measured at 1280x720 on
// llvmpipe, steep parallax with 32 layers: 164 ms a frame unrolled, 66 ms
// looping (bench/texture_bench.sh, docs/performance.md).
uniform int parallax_steps;
uniform vec3 environment_color;       // the sky when there is no skybox: the background
uniform float environment_reflect;    // k

// C_o = texture colour x base colour (material or vertex colour).
vec3 surfaceColor(vec2 uv, vec3 base)
{
#if HAS_DIFFUSE_MAP
    return texture(diffuse_map, uv).rgb * base;
#else
    return base;
#endif
}

// The factor on alpha_s: the specular map's red channel.
float specularScale(vec2 uv)
{
#if HAS_SPECULAR_MAP
    return texture(specular_map, uv).r;
#else
    return 1.0;
#endif
}

// TBN with columns T, B, N, re-orthonormalized after interpolation
// (Gram-Schmidt: T = normalize(T - (N.T) N), B = w (N x T)).
mat3 tangentFrame(vec3 n, vec3 t, float w)
{
    t = normalize(t - dot(t, n) * n);
    return mat3(t, w * cross(n, t), n);
}

// The normal map's normal in world space: n = normalize(TBN (2 texel - 1)),
// with its x and y scaled by the strength.
vec3 mappedNormal(vec2 uv, mat3 tbn)
{
    vec3 n_ts = texture(normal_map, uv).xyz * 2.0 - 1.0;
    n_ts.xy *= normal_strength;
    return normalize(tbn * n_ts);
}

// Parallax mapping in tangent space; v: unit vector to the eye in tangent space,
// h: the height map (1 = top), s: parallax_height_scale.
//   offset:    uv' = uv + h(uv) s v.xy / v.z
//   steep:     march parallax_steps layers from the top (height 1, at
//              uv + s v.xy / v.z) down to uv (height 0) until the ray is
//              at or below the height field
//   occlusion: steep, then interpolate between the last two layers where
//              the ray crossed the height field
vec2 parallaxUv(vec2 uv, vec3 v)
{
#if PARALLAX_MODE == PARALLAX_MODE_OFFSET
    float h = texture(height_map, uv).r;
    return uv + h * parallax_height_scale * v.xy / v.z;
#elif PARALLAX_MODE == PARALLAX_MODE_STEEP || PARALLAX_MODE == PARALLAX_MODE_OCCLUSION
    // Derivatives of the unshifted coordinates: the loop's control flow is not uniform.
    vec2 dx = dFdx(uv), dy = dFdy(uv);
    float layer = 1.0 / float(parallax_steps);
    vec2 top = uv + parallax_height_scale * v.xy / v.z;
    vec2 step_uv = (top - uv) * layer;
    vec2 cur = top;
    float ray = 1.0;
    float h = textureGrad(height_map, cur, dx, dy).r;
    vec2 prev = cur;
    float prev_ray = ray, prev_h = h;
    for (int i = 0; i < parallax_steps && h < ray; ++i) {
        prev = cur;
        prev_ray = ray;
        prev_h = h;
        cur -= step_uv;
        ray -= layer;
        h = textureGrad(height_map, cur, dx, dy).r;
    }
#if PARALLAX_MODE == PARALLAX_MODE_OCCLUSION
    // Where the line between the two layers meets the height field.
    float above = prev_ray - prev_h;  // > 0: the previous layer was above the surface
    float below = ray - h;            // <= 0: this one is at or below it
    if (above > 0.0) cur = mix(prev, cur, above / (above - below));
#endif
    return cur;
#else
    return uv;
#endif
}

// C = (1 - k) C + k sky(R), R = reflect(-V, N).
vec3 environment(vec3 c, vec3 n, vec3 p)
{
#if ENVIRONMENT == ENVIRONMENT_NONE
    return c;
#else
    vec3 r = reflect(-normalize(camera_position - p), n);
#if ENVIRONMENT == ENVIRONMENT_SKYBOX
    vec3 sky = texture(environment_map, r).rgb;
#else
    vec3 sky = environment_color;
#endif
    return mix(c, sky, environment_reflect);
#endif
}
