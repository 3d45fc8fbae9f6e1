// What happens to a lit colour after lighting, and the debug views.
// Specialized by TOON_LEVELS (0 = off), FOG_ENABLED (0/1) and DEBUG_VIEW
// (0 shaded, 1 normals, 2 depth, 3 uv).

uniform mat4 view;
uniform float camera_near;
uniform float camera_far;
uniform vec3 fog_color;     // C_fog
uniform float fog_distance; // d_fog

// Toon quantization: C = floor(C N) / N, on the lit colour, before fog.
vec3 toon(vec3 c)
{
#if TOON_LEVELS > 0
    return floor(c * float(TOON_LEVELS)) / float(TOON_LEVELS);
#else
    return c;
#endif
}

// Linear fog: C_final = (1 - g) C + g C_fog, g = min(|p - p_eye| / d_fog, 1).
vec3 fog(vec3 c, vec3 p)
{
#if FOG_ENABLED
    float g = min(length(p - camera_position) / fog_distance, 1.0);
    return (1.0 - g) * c + g * fog_color;
#else
    return c;
#endif
}

vec3 finishColor(vec3 lit, vec3 p)
{
    return fog(toon(lit), p);
}

// The debug views replace the shaded colour.
vec3 debugColor(vec3 n, vec2 uv, vec3 p)
{
#if DEBUG_VIEW == 1
    return 0.5 * n + 0.5;                         // world-space normal as colour
#elif DEBUG_VIEW == 2
    float z = -(view * vec4(p, 1.0)).z;           // linear eye-space depth
    return vec3(1.0 - clamp((z - camera_near) / (camera_far - camera_near), 0.0, 1.0));
#elif DEBUG_VIEW == 3
    return vec3(uv, 0.0);
#else
    return vec3(0.0);
#endif
}
