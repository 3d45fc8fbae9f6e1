// The window's camera controls, as maths on CameraSettings.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "geometry/orbit_camera.h"

namespace sp {
namespace {

glm::vec3 g(const Vec3& v) { return {v[0], v[1], v[2]}; }

TEST(OrbitCamera, OrbitKeepsTheDistanceToTheTarget) {
    CameraSettings c;
    orbitCamera(c, 300.0f, 0.0f);  // 90 degrees about +Y
    EXPECT_NEAR(glm::length(g(c.position)), 3.0f, 1e-4f);
    EXPECT_NEAR(c.position[1], 0.0f, 1e-4f);
    EXPECT_NEAR(std::fabs(c.position[0]), 3.0f, 1e-4f);
    orbitCamera(c, 0.0f, 100.0f);  // tilt 30 degrees
    EXPECT_NEAR(glm::length(g(c.position)), 3.0f, 1e-4f);
    EXPECT_NEAR(std::fabs(c.position[1]), 3.0f * std::sin(glm::radians(30.0f)), 1e-3f);
}

TEST(OrbitCamera, TiltStopsShortOfThePoles) {
    CameraSettings c;
    orbitCamera(c, 0.0f, 10000.0f);
    float elevation = glm::degrees(std::asin(c.position[1] / glm::length(g(c.position))));
    EXPECT_NEAR(std::fabs(elevation), 89.0f, 0.01f);
}

TEST(OrbitCamera, PanMovesTargetAndPositionTogether) {
    CameraSettings c;
    panCamera(c, 100.0f, 0.0f, 720.0f);
    EXPECT_NEAR(c.position[0] - c.target[0], 0.0f, 1e-5f);
    EXPECT_LT(c.target[0], 0.0f);  // dragging right moves the scene right: the camera goes left
    // The point at the target's depth follows the cursor: 720 px = the visible height.
    float visible = 2.0f * 3.0f * std::tan(glm::radians(25.0f));
    EXPECT_NEAR(-c.target[0], visible * 100.0f / 720.0f, 1e-4f);
}

TEST(OrbitCamera, ZoomApproachesButNeverPassesTheTarget) {
    CameraSettings c;
    zoomCamera(c, 1.0f);
    EXPECT_NEAR(glm::length(g(c.position)), 2.7f, 1e-4f);
    zoomCamera(c, 1000.0f);
    EXPECT_GT(glm::length(g(c.position)), c.near);
    CameraSettings o;
    o.projection = Projection::Orthographic;
    zoomCamera(o, -1.0f);
    EXPECT_NEAR(o.ortho_height, 4.0f / 0.9f, 1e-4f);
}

TEST(OrbitCamera, WarnsWhenDepthPrecisionCollapses) {
    CameraSettings c;
    EXPECT_TRUE(depthPrecisionWarning(c).empty());
    c.near = 1e-6f;
    EXPECT_FALSE(depthPrecisionWarning(c).empty());
}

}  // namespace
}  // namespace sp
