// What happens to a lit colour after lighting, and the debug views.
// Specialized by TOON_LEVELS (0 = off), FOG_ENABLED (0/1) and DEBUG_VIEW
// (DEBUG_VIEW_SHADED, _NORMALS, _DEPTH, _UV, _MIP_LEVELS, _TANGENTS,
// _DEPTH_BUFFER: the names of debug.view, defined by the renderer from the
// preset schema).

uniform mat4 view;
uniform float camera_near;
uniform float camera_far;
uniform vec3 fog_color;     // C_fog
uniform float fog_distance; // d_fog
uniform vec3 backface_color; // [debug] backface_color

// [debug] show_backfaces (SHOW_BACKFACES): a back face (gl_FrontFacing false) in its own flat colour,
// so that the inside of a surface tells itself apart from its outside; the colour unchanged otherwise.
vec4 faceColor(vec4 c)
{
#if SHOW_BACKFACES
    return gl_FrontFacing ? c : vec4(backface_color, 1.0);
#else
    return c;
#endif
}

// Toon quantization: C = floor(C N) / N, on the lit colour, before fog (toon_target = color;
// with toon_target = diffuse lighting.glsl quantizes the diffuse factor instead).
vec3 toon(vec3 c)
{
#if TOON_LEVELS > 0 && TOON_TARGET == TOON_TARGET_COLOR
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

#ifdef TEXTURES_INCLUDED
// The lit colour C to the framebuffer's: environment, toon, fog; a term view shows C itself.
// n: the unit normal, p: the world position.
vec3 shadedColor(vec3 c, vec3 n, vec3 p)
{
#if DEBUG_TERM_VIEW
    return c;
#else
    return finishColor(environment(c, n, p), p);
#endif
}
#endif

#if DEBUG_VIEW == DEBUG_VIEW_UV
uniform ivec2 texture_wrap;        // wrap_s, wrap_t: WRAP_REPEAT, WRAP_MIRRORED_REPEAT, WRAP_CLAMP_TO_EDGE, WRAP_CLAMP_TO_BORDER
uniform vec4 texture_border_color;

// A texture coordinate as the wrap mode folds it into [0, 1] (GL 4.6 section 8.14.2).
float wrapCoordinate(float x, int mode)
{
    if (mode == WRAP_REPEAT) return x - floor(x);
    if (mode == WRAP_MIRRORED_REPEAT) { float m = mod(x, 2.0); return m > 1.0 ? 2.0 - m : m; }
    return clamp(x, 0.0, 1.0);
}
#elif DEBUG_VIEW == DEBUG_VIEW_MIP_LEVELS
// Every level of this texture is one colour (texture/procedural_textures.h), and it is
// sampled with the scene's sampler: the colour shows which level the filter reads.
uniform sampler2D mip_level_map;
#endif

// The debug views replace the shaded colour. n: unit normal, uv: the texture
// coordinates (after uv_scale and uv_offset), p: world position, t: unit tangent.
vec3 debugColor(vec3 n, vec2 uv, vec3 p, vec3 t)
{
#if DEBUG_VIEW == DEBUG_VIEW_NORMALS
    return 0.5 * n + 0.5;                         // world-space normal as colour
#elif DEBUG_VIEW == DEBUG_VIEW_DEPTH
    float z = -(view * vec4(p, 1.0)).z;           // linear eye-space depth
    return vec3(1.0 - clamp((z - camera_near) / (camera_far - camera_near), 0.0, 1.0));
#elif DEBUG_VIEW == DEBUG_VIEW_UV
    bool border = texture_wrap.x == WRAP_CLAMP_TO_BORDER && (uv.x < 0.0 || uv.x > 1.0) || texture_wrap.y == WRAP_CLAMP_TO_BORDER && (uv.y < 0.0 || uv.y > 1.0);
    if (border) return texture_border_color.rgb;
    return vec3(wrapCoordinate(uv.x, texture_wrap.x), wrapCoordinate(uv.y, texture_wrap.y), 0.0);
#elif DEBUG_VIEW == DEBUG_VIEW_MIP_LEVELS
    return texture(mip_level_map, uv).rgb;
#elif DEBUG_VIEW == DEBUG_VIEW_TANGENTS
    return 0.5 * t + 0.5;                         // world-space tangent as colour
#elif DEBUG_VIEW == DEBUG_VIEW_DEPTH_BUFFER
    // What the depth buffer holds: d = (z_ndc + 1) / 2 = gl_FragCoord.z (glDepthRange 0..1),
    // shown as 1 - d so that near is white; its non-linear spread is the lesson.
    return vec3(1.0 - gl_FragCoord.z);
#else
    return vec3(0.0);
#endif
}
