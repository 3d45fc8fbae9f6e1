// The Phong illumination model of the course, shared by every shading model.
//
// Specialized at build time (see render/program_cache.cpp): NUM_LIGHTS is the
// number of enabled lights, a compile-time constant so the loop unrolls.
//
//   C = sum_i ( alpha_a C_li C_o
//             + alpha_d (n . u_li)+ C_li C_o
//             + alpha_s (u_ri . u_v)+^s_exp C_li )
//
// with u_li the unit vector from p to light i, u_ri = reflect(-u_li, n),
// u_v the unit vector from p to the camera and (x)+ = max(x, 0).
// Specular does not take the surface colour C_o. With a diffuse texture,
// C_o = texture colour x material colour; a specular map scales alpha_s.
//
// Linear distance attenuation, when d_att > 0:
//   C_li <- (1 - min(|p - p_li| / d_att, 1)) C_li
//
// The term views of debug.view keep one term (DEBUG_VIEW_AMBIENT, _DIFFUSE,
// _SPECULAR) or one light (DEBUG_VIEW_LIGHT_N: DEBUG_LIGHT is its index among
// the enabled lights, -1 for a disabled one) and drop the rest.
#define DEBUG_TERM_VIEW (DEBUG_VIEW >= DEBUG_VIEW_AMBIENT)
#define DEBUG_KEEPS_AMBIENT (DEBUG_VIEW != DEBUG_VIEW_DIFFUSE && DEBUG_VIEW != DEBUG_VIEW_SPECULAR)
#define DEBUG_KEEPS_DIFFUSE (DEBUG_VIEW != DEBUG_VIEW_AMBIENT && DEBUG_VIEW != DEBUG_VIEW_SPECULAR)
#define DEBUG_KEEPS_SPECULAR (DEBUG_VIEW != DEBUG_VIEW_AMBIENT && DEBUG_VIEW != DEBUG_VIEW_DIFFUSE)

uniform vec3 camera_position;      // p_eye, world space
uniform float material_ambient;    // alpha_a
uniform float material_diffuse;    // alpha_d
uniform float material_specular;   // alpha_s
uniform float material_shininess;  // s_exp

#if NUM_LIGHTS > 0
uniform vec3 light_position[NUM_LIGHTS];              // p_li, world space
uniform vec3 light_color[NUM_LIGHTS];                 // C_li
uniform float light_attenuation_distance[NUM_LIGHTS]; // d_att; 0 = none
#endif

// The sum split by what multiplies it: C = ambient_diffuse * C_o + specular.
// Flat and Gouraud shading light at vertices or centroids and bring in the
// texture colour per fragment, which this split makes exact.
struct LightTerms {
    vec3 ambient_diffuse;  // sum_i (alpha_a + alpha_d (n . u_li)+) C_li
    vec3 specular;         // sum_i alpha_s (u_ri . u_v)+^s_exp C_li
};

// p: world position, n: unit normal, alpha_s: the specular coefficient.
LightTerms phongTerms(vec3 p, vec3 n, float alpha_s)
{
    vec3 u_v = normalize(camera_position - p);
    LightTerms t;
    t.ambient_diffuse = vec3(0.0);
    t.specular = vec3(0.0);
#if NUM_LIGHTS > 0
    for (int i = 0; i < NUM_LIGHTS; ++i) {
#if DEBUG_VIEW >= DEBUG_VIEW_LIGHT_0
        if (i != DEBUG_LIGHT) continue;
#endif
        vec3 to_light = light_position[i] - p;
        vec3 u_l = normalize(to_light);
        vec3 c_l = light_color[i];
        float d_att = light_attenuation_distance[i];
        if (d_att > 0.0)
            c_l *= 1.0 - min(length(to_light) / d_att, 1.0);
        vec3 u_r = reflect(-u_l, n);
#if DEBUG_KEEPS_AMBIENT
        t.ambient_diffuse += material_ambient * c_l;
#endif
#if DEBUG_KEEPS_DIFFUSE
#if TOON_LEVELS > 0 && TOON_TARGET == TOON_TARGET_DIFFUSE
        // Cel bands: the diffuse factor quantized, floor((n . u_l)+ N) / N, before it colours.
        float lambert = floor(max(dot(n, u_l), 0.0) * float(TOON_LEVELS)) / float(TOON_LEVELS);
#else
        float lambert = max(dot(n, u_l), 0.0);
#endif
        t.ambient_diffuse += material_diffuse * lambert * c_l;
#endif
#if DEBUG_KEEPS_SPECULAR
        t.specular += alpha_s * pow(max(dot(u_r, u_v), 0.0), material_shininess) * c_l;
#endif
    }
#endif
    return t;
}

// p: world position, n: unit normal, c_o: surface colour.
vec3 phongIllumination(vec3 p, vec3 n, vec3 c_o)
{
    LightTerms t = phongTerms(p, n, material_specular);
    return t.ambient_diffuse * c_o + t.specular;
}
