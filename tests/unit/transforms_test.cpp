// The model, view and projection matrices against hand-worked cases.
#include <gtest/gtest.h>

#include "geometry/transforms.h"

namespace sp {
namespace {

void expectVec(const glm::vec4& got, const glm::vec4& want, float eps = 1e-5f) {
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], eps) << "component " << i;
}

TEST(Transforms, ModelIsTranslateRotateScale) {
    TransformSettings t;
    t.translate = {1, 2, 3};
    t.rotate = {0, 0, 90};
    t.scale = {2, 1, 1};
    // S: (1,0,0) -> (2,0,0); Rz(90): -> (0,2,0); T: -> (1,4,3).
    expectVec(modelMatrix(t) * glm::vec4(1, 0, 0, 1), {1, 4, 3, 1});
}

TEST(Transforms, RotationAppliesXThenYThenZ) {
    TransformSettings t;
    t.rotate = {90, 90, 0};
    // Rx(90): (0,1,0) -> (0,0,1); Ry(90): (0,0,1) -> (1,0,0).
    expectVec(modelMatrix(t) * glm::vec4(0, 1, 0, 0), {1, 0, 0, 0});
}

TEST(Transforms, NormalMatrixIsTheInverseTranspose) {
    TransformSettings t;
    t.scale = {2, 1, 1};
    // A 45-degree normal of a surface stretched along x leans towards +y.
    glm::vec3 n = normalMatrix(modelMatrix(t)) * glm::vec3(1, 1, 0);
    EXPECT_NEAR(n.x, 0.5f, 1e-6f);
    EXPECT_NEAR(n.y, 1.0f, 1e-6f);
}

TEST(Transforms, ViewLooksFromPositionToTarget) {
    CameraSettings c;  // (0,0,3) looking at the origin
    expectVec(viewMatrix(c) * glm::vec4(0, 0, 0, 1), {0, 0, -3, 1});
    c.position = {3, 0, 0};
    // Looking down -x with +y up, the camera's right is world -z.
    expectVec(viewMatrix(c) * glm::vec4(0, 0, 1, 1), {-1, 0, -3, 1});
}

TEST(Transforms, PerspectiveMapsNearAndFarToTheClipRange) {
    CameraSettings c;
    c.fov_y = 90.0f;
    c.near = 1.0f;
    c.far = 10.0f;
    glm::mat4 p = projectionMatrix(c, 2.0f);
    glm::vec4 n = p * glm::vec4(0, 1, -1, 1);  // top edge at the near plane: tan(45) = 1
    expectVec(n / n.w, {0, 1, -1, 1});
    glm::vec4 f = p * glm::vec4(20, 0, -10, 1);  // right edge at far: aspect 2 * 10
    expectVec(f / f.w, {1, 0, 1, 1});
}

TEST(Transforms, OrthographicShowsOrthoHeight) {
    CameraSettings c;
    c.projection = Projection::Orthographic;
    c.ortho_height = 4.0f;
    glm::mat4 p = projectionMatrix(c, 1.5f);
    expectVec(p * glm::vec4(3, 2, -c.near, 1), {1, 1, -1, 1});
}

}  // namespace
}  // namespace sp
