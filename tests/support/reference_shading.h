// The course's formulas computed on the CPU, independently of the shaders,
// so that tests can compare rendered pixels against them.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace sp::test {

struct RefLight {
    glm::vec3 position;
    glm::vec3 color{1.0f};
    float attenuation_distance = 0.0f;
};

struct RefMaterial {
    glm::vec3 color{0.8f, 0.5f, 0.3f};
    float ambient = 0.1f, diffuse = 0.7f, specular = 0.5f, shininess = 64.0f;
};

// Which terms phong() sums (the term views of debug.view keep one).
struct RefTerms {
    bool ambient = true, diffuse = true, specular = true;
};

// C = sum_i alpha_a C_li C_o + alpha_d (n.u_li)+ C_li C_o + alpha_s (u_ri.u_v)+^s C_li
inline glm::vec3 phong(const glm::vec3& p, const glm::vec3& n, const glm::vec3& eye,
                       const std::vector<RefLight>& lights, const RefMaterial& m, RefTerms terms = {}) {
    glm::vec3 c(0.0f);
    glm::vec3 u_v = glm::normalize(eye - p);
    for (const RefLight& l : lights) {
        glm::vec3 to_light = l.position - p;
        glm::vec3 u_l = glm::normalize(to_light);
        glm::vec3 c_l = l.color;
        if (l.attenuation_distance > 0.0f)
            c_l *= 1.0f - std::min(glm::length(to_light) / l.attenuation_distance, 1.0f);
        glm::vec3 u_r = glm::reflect(-u_l, n);
        if (terms.ambient) c += m.ambient * c_l * m.color;
        if (terms.diffuse) c += m.diffuse * std::max(glm::dot(n, u_l), 0.0f) * c_l * m.color;
        if (terms.specular) c += m.specular * std::pow(std::max(glm::dot(u_r, u_v), 0.0f), m.shininess) * c_l;
    }
    return c;
}

inline glm::vec3 toon(const glm::vec3& c, int levels) {
    return glm::floor(c * float(levels)) / float(levels);
}

inline glm::vec3 fog(const glm::vec3& c, const glm::vec3& p, const glm::vec3& eye, const glm::vec3& fog_color,
                     float d_fog) {
    float g = std::min(glm::length(p - eye) / d_fog, 1.0f);
    return (1.0f - g) * c + g * fog_color;
}

inline glm::vec3 saturate(const glm::vec3& c) { return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f)); }

// A perspective camera as the preset describes it, for casting pixel rays.
struct RefCamera {
    glm::vec3 position{0, 0, 3}, target{0, 0, 0}, up{0, 1, 0};
    float fov_y = 50.0f, near = 0.1f, far = 100.0f;
    int width = 320, height = 240;

    // The ray through the centre of pixel (x, y), y counted from the top row.
    void ray(int x, int y, glm::vec3& origin, glm::vec3& dir) const {
        glm::mat4 vp = glm::perspective(glm::radians(fov_y), float(width) / float(height), near, far) *
                       glm::lookAt(position, target, up);
        glm::mat4 inv = glm::inverse(vp);
        float nx = 2.0f * (float(x) + 0.5f) / float(width) - 1.0f;
        float ny = 1.0f - 2.0f * (float(y) + 0.5f) / float(height);
        glm::vec4 a = inv * glm::vec4(nx, ny, -1.0f, 1.0f), b = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
        origin = glm::vec3(a) / a.w;
        dir = glm::normalize(glm::vec3(b) / b.w - origin);
    }
};

// Where the pixel's ray meets a sphere, if it does.
inline std::optional<glm::vec3> hitSphere(const RefCamera& cam, int x, int y, const glm::vec3& centre,
                                          float radius) {
    glm::vec3 o, d;
    cam.ray(x, y, o, d);
    glm::vec3 oc = o - centre;
    float b = glm::dot(oc, d), c = glm::dot(oc, oc) - radius * radius;
    float disc = b * b - c;
    if (disc < 0.0f) return std::nullopt;
    float t = -b - std::sqrt(disc);
    if (t < 0.0f) return std::nullopt;
    return o + t * d;
}

// Where the pixel's ray meets the plane z = 0 (the built-in quad's), if it does in front of the camera.
inline std::optional<glm::vec3> hitPlaneZ0(const RefCamera& cam, int x, int y) {
    glm::vec3 o, d;
    cam.ray(x, y, o, d);
    if (std::fabs(d.z) < 1e-6f) return std::nullopt;
    float t = -o.z / d.z;
    if (t <= 0.0f) return std::nullopt;
    return o + t * d;
}

}  // namespace sp::test
