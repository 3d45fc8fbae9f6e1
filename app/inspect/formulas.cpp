#include "inspect/formulas.h"

#include <algorithm>
#include <cmath>

namespace sp::formulas {

glm::vec3 unitToLight(const glm::vec3& p, const glm::vec3& p_l) { return glm::normalize(p_l - p); }

glm::vec3 unitToEye(const glm::vec3& p, const glm::vec3& p_eye) { return glm::normalize(p_eye - p); }

glm::vec3 reflectedLight(const glm::vec3& u_l, const glm::vec3& n) { return glm::reflect(-u_l, n); }

float attenuationFactor(float d, float d_att) { return d_att > 0.0f ? 1.0f - std::min(d / d_att, 1.0f) : 1.0f; }

glm::vec3 ambientTerm(float alpha_a, const glm::vec3& c_l, const glm::vec3& c_o) { return alpha_a * c_l * c_o; }

glm::vec3 diffuseTerm(float alpha_d, const glm::vec3& n, const glm::vec3& u_l, const glm::vec3& c_l,
                      const glm::vec3& c_o) {
    return alpha_d * std::max(glm::dot(n, u_l), 0.0f) * c_l * c_o;
}

glm::vec3 specularTerm(float alpha_s, const glm::vec3& u_r, const glm::vec3& u_v, float s, const glm::vec3& c_l) {
    return alpha_s * std::pow(std::max(glm::dot(u_r, u_v), 0.0f), s) * c_l;
}

float toonDiffuseFactor(float n_dot_l, int levels) {
    return std::floor(std::max(n_dot_l, 0.0f) * float(levels)) / float(levels);
}

glm::vec3 diffuseTermOfFactor(float alpha_d, float factor, const glm::vec3& c_l, const glm::vec3& c_o) {
    return alpha_d * factor * c_l * c_o;
}

glm::vec3 toonQuantize(const glm::vec3& c, int levels) {
    if (levels <= 0) return c;
    return glm::floor(c * float(levels)) / float(levels);
}

float fogFactor(const glm::vec3& p, const glm::vec3& p_eye, float d_fog) {
    return std::min(glm::length(p - p_eye) / d_fog, 1.0f);
}

glm::vec3 applyFog(const glm::vec3& c, float g, const glm::vec3& c_fog) { return (1.0f - g) * c + g * c_fog; }

glm::vec3 reflectedView(const glm::vec3& u_v, const glm::vec3& n) { return glm::reflect(-u_v, n); }

glm::vec3 environmentMix(const glm::vec3& c, const glm::vec3& sky, float k) { return glm::mix(c, sky, k); }

glm::vec3 faceNormal(const std::array<glm::vec3, 3>& p, const std::array<glm::vec3, 3>& vertex_normals) {
    glm::vec3 n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    if (glm::dot(n, vertex_normals[0] + vertex_normals[1] + vertex_normals[2]) < 0.0f) n = -n;
    return n;
}

glm::vec3 barycentric(const glm::vec3& p, const std::array<glm::vec3, 3>& v) {
    // Solved in the plane by areas: the least-squares answer for a p slightly off it.
    const glm::vec3 e0 = v[1] - v[0], e1 = v[2] - v[0], e2 = p - v[0];
    const double d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
    const double d20 = glm::dot(e2, e0), d21 = glm::dot(e2, e1);
    const double det = d00 * d11 - d01 * d01;
    if (std::fabs(det) < 1e-30) return {1.0f, 0.0f, 0.0f};  // a degenerate triangle
    const double beta = (d11 * d20 - d01 * d21) / det, gamma = (d00 * d21 - d01 * d20) / det;
    return {float(1.0 - beta - gamma), float(beta), float(gamma)};
}

TriangleAreas barycentricAreas(const glm::vec3& p, const std::array<glm::vec3, 3>& v) {
    auto area = [](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
        return 0.5f * glm::length(glm::cross(b - a, c - a));
    };
    return {area(v[0], v[1], v[2]), area(p, v[1], v[2]), area(v[0], p, v[2]), area(v[0], v[1], p)};
}

glm::vec3 instanceOffset(int i, const std::array<int, 3>& count, const glm::vec3& spacing) {
    const glm::ivec3 cell(i % count[0], (i / count[0]) % count[1], i / (count[0] * count[1]));
    return (glm::vec3(cell) - 0.5f * glm::vec3(count[0] - 1, count[1] - 1, count[2] - 1)) * spacing;
}

glm::vec3 mappedNormal(const glm::vec3& texel, const glm::mat3& tbn, float strength) {
    glm::vec3 n_ts = texel * 2.0f - 1.0f;
    n_ts.x *= strength;
    n_ts.y *= strength;
    return glm::normalize(tbn * n_ts);
}

float mipLambda(const glm::vec4& d, int width, int height, float bias, float min_lod, float max_lod) {
    const float rho_x = std::hypot(d.x * float(width), d.y * float(height));
    const float rho_y = std::hypot(d.z * float(width), d.w * float(height));
    const float rho = std::max(rho_x, rho_y);
    const float lambda = rho > 0.0f ? std::log2(rho) + bias : min_lod;
    return std::clamp(lambda, min_lod, max_lod);
}

float depthBufferValue(float z_ndc) { return 0.5f * z_ndc + 0.5f; }

uint32_t depthBufferBits(float d) {
    return uint32_t(std::lround(double(std::clamp(d, 0.0f, 1.0f)) * double((1u << 24) - 1)));
}

}  // namespace sp::formulas
