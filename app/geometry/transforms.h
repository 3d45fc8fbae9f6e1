// The model, view and projection matrices of the course.
//   Model = T * R * S, with R = Rz * Ry * Rx (rotate about X first, then Y, then Z)
//   View = look-at(position, target, up)
//   Projection = the OpenGL perspective (fov_y, aspect = width / height, near, far)
//                or orthographic with `ortho_height` world units visible vertically.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace sp {

inline glm::vec3 toGlm(const Vec3& v) { return {v[0], v[1], v[2]}; }

glm::mat4 modelMatrix(const TransformSettings& t);
glm::mat3 normalMatrix(const glm::mat4& model);  // inverse transpose of the upper 3x3
glm::mat4 viewMatrix(const CameraSettings& c);
glm::mat4 projectionMatrix(const CameraSettings& c, float aspect);

// The camera for a view of aspect `view_aspect` that keeps the framing of a frame of `framed_aspect`
// (a preset's [output], which its headless render has): a narrower view widens the field of view so that
// the framed width stays in view, tan(fov_y' / 2) = tan(fov_y / 2) x framed_aspect / view_aspect (an
// orthographic camera's height grows by the same ratio); a view as wide or wider keeps fov_y and shows
// more at the sides. The window's docked view, a narrow window and a split's halves draw through it.
CameraSettings framedCamera(CameraSettings c, float framed_aspect, float view_aspect);

}  // namespace sp
