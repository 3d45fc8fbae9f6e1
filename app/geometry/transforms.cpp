#include "geometry/transforms.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace sp {

glm::mat4 modelMatrix(const TransformSettings& t) {
    glm::mat4 T = glm::translate(glm::mat4(1.0f), toGlm(t.translate));
    glm::mat4 R(1.0f);
    R = glm::rotate(R, glm::radians(t.rotate[2]), glm::vec3(0, 0, 1));
    R = glm::rotate(R, glm::radians(t.rotate[1]), glm::vec3(0, 1, 0));
    R = glm::rotate(R, glm::radians(t.rotate[0]), glm::vec3(1, 0, 0));
    glm::mat4 S = glm::scale(glm::mat4(1.0f), toGlm(t.scale));
    return T * R * S;
}

glm::mat3 normalMatrix(const glm::mat4& model) {
    return glm::transpose(glm::inverse(glm::mat3(model)));
}

glm::mat4 viewMatrix(const CameraSettings& c) {
    return glm::lookAt(toGlm(c.position), toGlm(c.target), toGlm(c.up));
}

glm::mat4 projectionMatrix(const CameraSettings& c, float aspect) {
    if (c.projection == Projection::Orthographic) {
        float h = 0.5f * c.ortho_height, w = h * aspect;
        return glm::ortho(-w, w, -h, h, c.near, c.far);
    }
    return glm::perspective(glm::radians(c.fov_y), aspect, c.near, c.far);
}

CameraSettings framedCamera(CameraSettings c, float framed_aspect, float view_aspect) {
    if (!(framed_aspect > 0.0f) || !(view_aspect > 0.0f) || view_aspect >= framed_aspect) return c;
    const float ratio = framed_aspect / view_aspect;
    if (c.projection == Projection::Orthographic) {
        c.ortho_height *= ratio;
    } else {
        // Below 180 degrees, whatever the ratio: the projection stays defined.
        const float half = std::atan(std::tan(glm::radians(c.fov_y) * 0.5f) * ratio);
        c.fov_y = std::min(glm::degrees(2.0f * half), 179.0f);
    }
    return c;
}

}  // namespace sp
