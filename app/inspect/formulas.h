// The course's formulas on the CPU, one function each, named as in the notes
// and computed in single precision as the shaders compute them. The pixel
// inspector evaluates a probed fragment with these (fragment_inspector.h);
// the GLSL they mirror is named beside each.
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace sp::formulas {

// u_l = (p_l - p) / |p_l - p|, the unit vector from p to the light (lighting.glsl).
glm::vec3 unitToLight(const glm::vec3& p, const glm::vec3& p_l);
// u_v = (p_eye - p) / |p_eye - p|, the unit vector from p to the eye.
glm::vec3 unitToEye(const glm::vec3& p, const glm::vec3& p_eye);
// u_r = reflect(-u_l, n) = 2 (n . u_l) n - u_l.
glm::vec3 reflectedLight(const glm::vec3& u_l, const glm::vec3& n);
// Linear attenuation: 1 - min(d / d_att, 1); 1 when d_att <= 0 (none).
float attenuationFactor(float d, float d_att);
// alpha_a C_l C_o.
glm::vec3 ambientTerm(float alpha_a, const glm::vec3& c_l, const glm::vec3& c_o);
// alpha_d (n . u_l)+ C_l C_o.
glm::vec3 diffuseTerm(float alpha_d, const glm::vec3& n, const glm::vec3& u_l, const glm::vec3& c_l,
                      const glm::vec3& c_o);
// alpha_s (u_r . u_v)+^s C_l.
glm::vec3 specularTerm(float alpha_s, const glm::vec3& u_r, const glm::vec3& u_v, float s, const glm::vec3& c_l);

// Cel bands (toon_target = diffuse): the diffuse factor floor((n . u_l)+ N) / N (lighting.glsl).
float toonDiffuseFactor(float n_dot_l, int levels);
// alpha_d f C_l C_o for a given diffuse factor f.
glm::vec3 diffuseTermOfFactor(float alpha_d, float factor, const glm::vec3& c_l, const glm::vec3& c_o);

// Toon: floor(C N) / N per channel (surface.glsl's toon).
glm::vec3 toonQuantize(const glm::vec3& c, int levels);
// Linear fog: g = min(|p - p_eye| / d_fog, 1) and C' = (1 - g) C + g C_fog.
float fogFactor(const glm::vec3& p, const glm::vec3& p_eye, float d_fog);
glm::vec3 applyFog(const glm::vec3& c, float g, const glm::vec3& c_fog);
// Environment mapping: R = reflect(-u_v, n) and C' = (1 - k) C + k sky(R) (textures.glsl).
glm::vec3 reflectedView(const glm::vec3& u_v, const glm::vec3& n);
glm::vec3 environmentMix(const glm::vec3& c, const glm::vec3& sky, float k);

// Flat shading's face normal: normalize((p1 - p0) x (p2 - p0)), turned to the side the
// vertex normals point to (flat.geom).
glm::vec3 faceNormal(const std::array<glm::vec3, 3>& p, const std::array<glm::vec3, 3>& vertex_normals);
// (alpha, beta, gamma) with p = alpha p1 + beta p2 + gamma p3 for p in the triangle's plane (the notes'
// numbering: p1, p2, p3 are v[0], v[1], v[2]).
glm::vec3 barycentric(const glm::vec3& p, const std::array<glm::vec3, 3>& v);
// The areas the barycentric coordinates are the ratios of, in the triangle's own space (world space for
// the inspector): A = |(p2 - p1) x (p3 - p1)| / 2 and the sub-triangles facing each vertex,
// A1 = area(p, p2, p3), A2 = area(p1, p, p3), A3 = area(p1, p2, p); alpha = A1 / A, beta = A2 / A,
// gamma = A3 / A for p inside the triangle.
struct TriangleAreas {
    float whole = 0.0f, a1 = 0.0f, a2 = 0.0f, a3 = 0.0f;
};
TriangleAreas barycentricAreas(const glm::vec3& p, const std::array<glm::vec3, 3>& v);
// An instanced copy's offset: cell (i mod nx, (i / nx) mod ny, i / (nx ny)) - (count - 1) / 2,
// times the spacing (instancing.glsl).
glm::vec3 instanceOffset(int i, const std::array<int, 3>& count, const glm::vec3& spacing);

// The normal map's normal: normalize(TBN (2 texel - 1)) with x, y scaled by the strength.
glm::vec3 mappedNormal(const glm::vec3& texel, const glm::mat3& tbn, float strength);

// The level of detail of a texture lookup (GL 4.6 section 8.14.1): with rho =
// max(|d(uv)/dx| (w, h), |d(uv)/dy| (w, h)), lambda = log2(rho) + bias, clamped to [min_lod, max_lod].
float mipLambda(const glm::vec4& uv_derivatives, int width, int height, float bias, float min_lod, float max_lod);

// The depth buffer's value of a fragment: d = (z_ndc + 1) / 2 (glDepthRange 0..1), and as
// stored in 24 bits: round(d (2^24 - 1)).
float depthBufferValue(float z_ndc);
uint32_t depthBufferBits(float d);

}  // namespace sp::formulas
