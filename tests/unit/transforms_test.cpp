// The model, view and projection matrices against hand-worked cases.
#include <cmath>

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

// Issue #24: a view narrower than the preset's frame keeps the frame's width in view. The right edge of
// a 16:9 frame at the depth z = -1 (x = tan(fov / 2) x 16/9) is the right edge of a 1:1 view.
TEST(Transforms, ANarrowerViewKeepsThePresetsWidthInView) {
    CameraSettings c;
    c.fov_y = 50.0f;
    const float framed = 16.0f / 9.0f;
    const float edge = std::tan(glm::radians(25.0f)) * framed;
    const CameraSettings narrow = framedCamera(c, framed, 1.0f);
    EXPECT_NEAR(std::tan(glm::radians(narrow.fov_y) / 2.0f), std::tan(glm::radians(25.0f)) * framed, 1e-5f);
    glm::vec4 right = projectionMatrix(narrow, 1.0f) * glm::vec4(edge, 0, -1, 1);
    EXPECT_NEAR(right.x / right.w, 1.0f, 1e-5f);
    // As wide or wider: the camera is the preset's (more is seen at the sides).
    EXPECT_EQ(framedCamera(c, framed, framed), c);
    EXPECT_EQ(framedCamera(c, framed, 2.5f), c);
    // Orthographic: the visible height grows by the same ratio, so the width stays ortho_height x 16/9.
    c.projection = Projection::Orthographic;
    c.ortho_height = 4.0f;
    EXPECT_NEAR(framedCamera(c, framed, 0.8f).ortho_height, 4.0f * framed / 0.8f, 1e-5f);
    // A degenerate frame or view changes nothing; an extreme ratio stays under 180 degrees.
    c.projection = Projection::Perspective;
    EXPECT_EQ(framedCamera(c, 0.0f, 1.0f), c);
    EXPECT_LT(framedCamera(c, framed, 1e-6f).fov_y, 180.0f);
}

}  // namespace
}  // namespace sp
