#include "geometry/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace sp {

namespace {
glm::vec3 v(const Vec3& a) { return {a[0], a[1], a[2]}; }
Vec3 a(const glm::vec3& x) { return {x.x, x.y, x.z}; }
}  // namespace

void orbitCamera(CameraSettings& c, float dx, float dy) {
    const glm::vec3 target = v(c.target), up = glm::normalize(v(c.up));
    glm::vec3 offset = v(c.position) - target;
    const float r = glm::length(offset);
    if (r <= 0.0f) return;
    // Turn about the up axis.
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(-0.3f * dx), up) * glm::vec4(offset, 0.0f));
    // Tilt about the camera's right axis, keeping clear of the poles.
    const float elevation = std::asin(std::clamp(glm::dot(offset / r, up), -1.0f, 1.0f));
    const float limit = glm::radians(89.0f);
    const float tilt = std::clamp(glm::radians(0.3f * dy), -limit - elevation, limit - elevation);
    const glm::vec3 right = glm::normalize(glm::cross(up, offset));
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), -tilt, right) * glm::vec4(offset, 0.0f));
    c.position = a(target + offset);
}

void panCamera(CameraSettings& c, float dx, float dy, float viewport_height) {
    const glm::vec3 target = v(c.target), position = v(c.position);
    const glm::vec3 forward = glm::normalize(target - position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, v(c.up)));
    const glm::vec3 up = glm::cross(right, forward);
    // World units per pixel at the target's depth.
    const float visible = c.projection == Projection::Orthographic
                              ? c.ortho_height
                              : 2.0f * glm::length(target - position) * std::tan(glm::radians(c.fov_y) * 0.5f);
    const float scale = visible / std::max(viewport_height, 1.0f);
    const glm::vec3 shift = (-dx * right + dy * up) * scale;
    c.position = a(position + shift);
    c.target = a(target + shift);
}

void zoomCamera(CameraSettings& c, float steps) {
    const float factor = std::pow(0.9f, steps);
    if (c.projection == Projection::Orthographic) {
        c.ortho_height = std::clamp(c.ortho_height * factor, 1e-3f, 1e5f);
        return;
    }
    const glm::vec3 target = v(c.target);
    glm::vec3 offset = v(c.position) - target;
    const float r = glm::length(offset);
    const float new_r = std::clamp(r * factor, std::max(c.near * 1.5f, 1e-3f), 1e5f);
    c.position = a(target + offset * (new_r / r));
}

std::string depthPrecisionWarning(const CameraSettings& c) {
    // With a 24-bit depth buffer the smallest depth step at distance z is about
    // z^2 / (near * 2^24); at the target's distance it should stay well below 1%.
    const float z = glm::length(v(c.target) - v(c.position));
    const float step = z * z / (c.near * float(1 << 24));
    if (c.projection == Projection::Perspective && (c.far / c.near > 1e6f || step > 0.01f * z))
        return "near is very small for far: depth precision collapses and surfaces z-fight";
    return {};
}

}  // namespace sp
