// Tangent frames from positions and UVs (geometry/tangent_space.h).
#include <gtest/gtest.h>

#include "geometry/builtin_meshes.h"
#include "geometry/tangent_space.h"

namespace sp {
namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(TangentSpace, QuadTangentIsDpDuWithRightHandedBitangent) {
    MeshData quad = *makeBuiltinMesh("quad", 1);
    computeTangents(quad);
    for (const Vertex& v : quad.vertices) {
        expectNear(glm::vec3(v.tangent), {1, 0, 0});
        EXPECT_EQ(v.tangent.w, 1.0f);  // B = N x T = +Y = dp/dv
    }
}

TEST(TangentSpace, PlaneBitangentFollowsV) {
    // plane: p = (2u - 1, 0, 1 - 2v): T = +X, B = dp/dv = -Z, N = +Y; N x T = -Z, so w = +1.
    MeshData plane = *makeBuiltinMesh("plane", 4);
    computeTangents(plane);
    for (const Vertex& v : plane.vertices) {
        expectNear(glm::vec3(v.tangent), {1, 0, 0});
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
}

TEST(TangentSpace, MirroredUvsGiveNegativeHandedness) {
    MeshData m;
    const glm::vec3 n(0, 0, 1);
    // u runs along -X: T = -X; v along +Y: B = +Y = -(N x T), so w = -1.
    m.vertices = {Vertex{{0, 0, 0}, n, {1, 0}}, Vertex{{1, 0, 0}, n, {0, 0}}, Vertex{{0, 1, 0}, n, {1, 1}}};
    m.indices = {0, 1, 2};
    computeTangents(m);
    for (const Vertex& v : m.vertices) {
        expectNear(glm::vec3(v.tangent), {-1, 0, 0});
        EXPECT_EQ(v.tangent.w, -1.0f);
    }
}

TEST(TangentSpace, SkewedUvsSolveTheTwoByTwoSystem) {
    // E1 = (2,0,0) with duv (1, 0.5); E2 = (0,2,0) with duv (0, 1): T = dp/du = (2, -1, 0), B = (0, 2, 0).
    MeshData m;
    const glm::vec3 n(0, 0, 1);
    m.vertices = {Vertex{{0, 0, 0}, n, {0, 0}}, Vertex{{2, 0, 0}, n, {1, 0.5f}}, Vertex{{0, 2, 0}, n, {0, 1}}};
    m.indices = {0, 1, 2};
    computeTangents(m);
    expectNear(glm::vec3(m.vertices[0].tangent), glm::normalize(glm::vec3(2, -1, 0)));
    EXPECT_EQ(m.vertices[0].tangent.w, 1.0f);
}

TEST(TangentSpace, SphereFramesAreOrthonormalAndFollowU) {
    MeshData sphere = *makeBuiltinMesh("sphere", 32);
    computeTangents(sphere);
    for (const Vertex& v : sphere.vertices) {
        glm::vec3 t(v.tangent);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-4f);
        EXPECT_NEAR(glm::dot(t, v.normal), 0.0f, 1e-4f);
        EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
        // Away from the poles u runs around +Y: T is horizontal (to within the tilt that
        // averaging chords of neighbouring latitudes gives: 0.0025 at 62 degrees, resolution 32).
        if (std::fabs(v.normal.y) < 0.9f) {
            EXPECT_NEAR(t.y, 0.0f, 4e-3f) << v.position.x << "," << v.position.y << "," << v.position.z;
        }
    }
}

TEST(TangentSpace, DegenerateUvsStillGiveAUnitPerpendicular) {
    MeshData m;
    const glm::vec3 n(0, 0, 1);
    m.vertices = {Vertex{{0, 0, 0}, n, {0.5f, 0.5f}}, Vertex{{1, 0, 0}, n, {0.5f, 0.5f}}, Vertex{{0, 1, 0}, n, {0.5f, 0.5f}}};
    m.indices = {0, 1, 2};
    computeTangents(m);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), n), 0.0f, 1e-5f);
    }
}

}  // namespace
}  // namespace sp
