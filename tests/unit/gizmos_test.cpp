// The gizmos' geometry: the frustum drawn in the observer inset is the camera's own (the corners of
// NDC's cube through the inverse of Projection View, by GLM), and the light lines and axes are where the
// scene says.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/gizmos.h"
#include "geometry/transforms.h"

namespace sp {
namespace {

// The corner of NDC (x, y, z) in world space: inverse(P V) (x, y, z, 1), divided by w.
glm::vec3 unproject(const CameraSettings& c, float aspect, float x, float y, float z) {
    const glm::vec4 p = glm::inverse(projectionMatrix(c, aspect) * viewMatrix(c)) * glm::vec4(x, y, z, 1.0f);
    return glm::vec3(p) / p.w;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tol, const char* what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(Gizmos, TheFrustumsCornersAreTheInverseOfProjectionView) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        CameraSettings c;
        c.projection = projection;
        c.position = {3.0f, 2.0f, 4.0f};
        c.target = {0.5f, 0.0f, -0.5f};
        c.fov_y = 40.0f;
        c.near = 0.5f;
        c.far = 4.0f;  // nearer than the cut (1.6 x the distance, 11.1): drawn whole
        c.ortho_height = 3.0f;
        const float aspect = 1.5f;
        const std::vector<GizmoLine> lines = frustumLines(c, aspect);
        // The first four lines: the near rectangle, bl br tr tl; the next four: the far one.
        ASSERT_GE(lines.size(), 8u);
        const float xs[4] = {-1, 1, 1, -1}, ys[4] = {-1, -1, 1, 1};
        for (int i = 0; i < 4; ++i) {
            expectNear(lines[size_t(i)].a, unproject(c, aspect, xs[i], ys[i], -1.0f), 1e-3f, "near corner");
            expectNear(lines[size_t(4 + i)].a, unproject(c, aspect, xs[i], ys[i], 1.0f), 1e-3f, "far corner");
        }
        EXPECT_EQ(lines[0].color, glm::vec3(1.0f, 0.9f, 0.2f));  // near: yellow
    }
}

TEST(Gizmos, AFarPlaneBeyondTheCutIsDrawnDashedAtTheCut) {
    CameraSettings c;  // at (0, 0, 3) looking at the origin, far 100
    const std::vector<GizmoLine> lines = frustumLines(c, 1.0f);
    // The far rectangle is cut at 1.6 x 3 = 4.8 in front of the eye, in dashes (6 a side).
    const glm::vec3 corner = lines[4].a;
    EXPECT_NEAR(corner.z, 3.0f - kObserverFarCut * 3.0f, 1e-4f);
    EXPECT_GT(lines.size(), 4u + 24u);
    EXPECT_EQ(lines[4].color, glm::vec3(1.0f, 0.55f, 0.1f));
}

TEST(Gizmos, TheObserverSeesTheWholeShownFrustum) {
    CameraSettings c;
    c.position = {2.0f, 1.0f, 5.0f};
    const float aspect = 16.0f / 9.0f;
    const CameraSettings o = observerCamera(c, aspect);
    const glm::mat4 vp = projectionMatrix(o, aspect) * viewMatrix(o);
    for (const GizmoLine& l : frustumLines(c, aspect))
        for (const glm::vec3& p : {l.a, l.b}) {
            const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
            ASSERT_GT(clip.w, 0.0f);
            EXPECT_LE(std::abs(clip.y / clip.w), 1.0f) << "a frustum point outside the observer's view";
            EXPECT_LE(std::abs(clip.x / clip.w), 1.0f);
        }
}

TEST(Gizmos, LightLinesRunFromEachEnabledLightToTheObject) {
    Scene s;
    s.objects.resize(2);
    s.objects[1].transform.translate = {1.0f, 2.0f, 3.0f};
    s.lights.resize(3);
    s.lights[0].position = {5, 0, 0};
    s.lights[0].color = {2.0f, 1.0f, 0.0f};
    s.lights[1].enabled = false;
    s.lights[2].position = {0, 5, 0};
    s.lights[2].color = {0.2f, 0.4f, 0.6f};
    const auto lines = lightLines(s, 1);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0].a, glm::vec3(5, 0, 0));
    EXPECT_EQ(lines[0].b, glm::vec3(1, 2, 3));
    EXPECT_EQ(lines[0].color, glm::vec3(1.0f, 0.5f, 0.0f));  // brought into [0, 1] by its peak
    EXPECT_EQ(lines[1].color, glm::vec3(0.2f, 0.4f, 0.6f));
    EXPECT_TRUE(lightLines(s, 7).empty());
    EXPECT_EQ(axisLines()[0].b, glm::vec3(kAxisLength, 0, 0));
}

TEST(Gizmos, TheInsetIsTwoFifthsAtTheBottomRight) {
    const InsetRect r = observerInset(100, 0, 1200, 600);
    EXPECT_EQ(r.width, 480);
    EXPECT_EQ(r.height, 240);
    EXPECT_EQ(r.x, 100 + 1200 - 480 - 8);
    EXPECT_EQ(r.y, 8);
    EXPECT_TRUE(r.contains(r.x, r.y));
    EXPECT_FALSE(r.contains(r.x - 1, r.y));
}

}  // namespace
}  // namespace sp
