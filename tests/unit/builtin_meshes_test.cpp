// The built-in meshes: sizes, counts, unit normals, UVs in [0,1], outward winding.
#include <gtest/gtest.h>

#include "geometry/builtin_meshes.h"
#include "geometry/mesh_analysis.h"

namespace sp {
namespace {

void expectWellFormed(const MeshData& m, const char* name) {
    SCOPED_TRACE(name);
    ASSERT_FALSE(m.indices.empty());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
        EXPECT_GE(v.uv.x, 0.0f);
        EXPECT_LE(v.uv.x, 1.0f);
        EXPECT_GE(v.uv.y, 0.0f);
        EXPECT_LE(v.uv.y, 1.0f);
    }
    // Counter-clockwise from the front: the geometric normal agrees with the vertex normals.
    int agree = 0, total = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const Vertex &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]], &c = m.vertices[m.indices[t + 2]];
        glm::vec3 g = glm::cross(b.position - a.position, c.position - a.position);
        if (glm::length(g) < 1e-9f) continue;  // pole triangles
        ++total;
        agree += glm::dot(g, a.normal + b.normal + c.normal) > 0.0f ? 1 : 0;
    }
    EXPECT_EQ(agree, total);
}

TEST(BuiltinMeshes, SphereIsAUnitGrid) {
    MeshData m = makeSphere(16);
    expectWellFormed(m, "sphere");
    EXPECT_EQ(m.vertices.size(), 17u * 17u);
    // Two triangles a quad, but one in each quad of the two pole rows: the other would have no area.
    EXPECT_EQ(m.triangleCount(), 2u * 16u * 16u - 2u * 16u);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(v.normal, v.position), 1.0f, 1e-5f);
    }
    // 256 x 256 is the benchmark's ~130,000-triangle sphere (131,072 before the pole triangles went).
    EXPECT_EQ(makeSphere(256).triangleCount(), 130560u);
}

TEST(BuiltinMeshes, CubeHas24VerticesAndFaceNormals) {
    MeshData m = makeCube();
    expectWellFormed(m, "cube");
    EXPECT_EQ(m.vertices.size(), 24u);
    EXPECT_EQ(m.triangleCount(), 12u);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(std::max({std::fabs(v.position.x), std::fabs(v.position.y), std::fabs(v.position.z)}), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(v.position, v.normal), 1.0f, 1e-6f);  // on the face the normal points out of
    }
}

TEST(BuiltinMeshes, FlatShapes) {
    MeshData plane = makePlane(4);
    expectWellFormed(plane, "plane");
    for (const Vertex& v : plane.vertices) {
        EXPECT_EQ(v.position.y, 0.0f);
        EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
    }
    MeshData quad = makeQuad();
    expectWellFormed(quad, "quad");
    EXPECT_EQ(quad.triangleCount(), 2u);
    EXPECT_EQ(quad.vertices.size(), 4u);
    MeshData tri = makeTriangle();
    expectWellFormed(tri, "triangle");
    EXPECT_EQ(tri.vertices[0].position, glm::vec3(-1, -1, 0));
    EXPECT_EQ(tri.vertices[0].color, glm::vec3(1, 0, 0));
    EXPECT_EQ(tri.vertices[1].color, glm::vec3(0, 1, 0));
    EXPECT_EQ(tri.vertices[2].color, glm::vec3(0, 0, 1));
}

TEST(BuiltinMeshes, TorusAndCylinder) {
    MeshData torus = makeTorus(24);
    expectWellFormed(torus, "torus");
    for (const Vertex& v : torus.vertices) {
        float ring = std::sqrt(v.position.x * v.position.x + v.position.z * v.position.z) - 1.0f;
        EXPECT_NEAR(ring * ring + v.position.y * v.position.y, 0.16f, 1e-4f);
    }
    MeshData cyl = makeCylinder(24);
    expectWellFormed(cyl, "cylinder");
    for (const Vertex& v : cyl.vertices) EXPECT_LE(std::fabs(v.position.y), 1.0f);
}

// The course's formula, per vertex index: n_i = sum n_t / |sum n_t|.
TEST(BuiltinMeshes, SmoothNormalsAreTheNormalizedSumOfTheUnitNormalsOfTheTrianglesUsingEachIndex) {
    // Two triangles share the edge (0,1); index 0 and 1 get the normalized sum of both unit normals,
    // each weighted once however large its triangle.
    MeshData m;
    for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 5, 0), glm::vec3(0.5f, 0, -1)})
        m.vertices.push_back(Vertex{p});
    m.indices = {0, 1, 2, 1, 0, 3};
    computeSmoothNormals(m);
    const glm::vec3 n1(0, 0, 1), n2 = glm::normalize(glm::cross(glm::vec3(-1, 0, 0), glm::vec3(-0.5f, 0, -1)));
    const glm::vec3 shared = glm::normalize(n1 + n2);
    for (int i : {0, 1}) EXPECT_NEAR(glm::length(m.vertices[size_t(i)].normal - shared), 0.0f, 1e-6f) << i;
    EXPECT_NEAR(glm::length(m.vertices[2].normal - n1), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(m.vertices[3].normal - n2), 0.0f, 1e-6f);
}

TEST(BuiltinMeshes, A24VertexCubeStaysSharpWhenSmoothedAndAWeldedOneIsRound) {
    MeshData sharp = makeCube();
    ASSERT_EQ(sharp.vertices.size(), 24u);
    MeshData face_normals = sharp;
    computeSmoothNormals(sharp);
    for (size_t i = 0; i < sharp.vertices.size(); ++i)
        EXPECT_NEAR(glm::length(sharp.vertices[i].normal - face_normals.vertices[i].normal), 0.0f, 1e-6f) << i;

    MeshData round = makeCube();
    weldVertices(round);
    EXPECT_EQ(round.vertices.size(), 8u);
    EXPECT_EQ(round.indices.size(), 36u);
    computeSmoothNormals(round);
    // A corner's index is used by 2 triangles of each of 3 faces, and 2 triangles of one face count twice
    // when both use it; the sum of unit normals still points along the diagonal only where counts match.
    for (const Vertex& v : round.vertices) {
        glm::vec3 sum(0.0f);
        for (size_t t = 0; t < round.indices.size(); t += 3) {
            bool uses = false;
            for (int k = 0; k < 3; ++k) uses |= round.vertices[round.indices[t + size_t(k)]].position == v.position;
            if (!uses) continue;
            const glm::vec3 &a = round.vertices[round.indices[t]].position, &b = round.vertices[round.indices[t + 1]].position,
                            &c = round.vertices[round.indices[t + 2]].position;
            sum += glm::normalize(glm::cross(b - a, c - a));
        }
        EXPECT_NEAR(glm::length(v.normal - glm::normalize(sum)), 0.0f, 1e-5f);
        EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position)), 0.9f);  // round: it leans along the corner
    }
}

TEST(BuiltinMeshes, FlatNormalsDuplicateEveryVertexPerTriangle) {
    MeshData m = makeSphere(8);
    const size_t triangles = m.triangleCount();
    makeFlatNormals(m);
    ASSERT_EQ(m.vertices.size(), 3 * triangles);
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 &a = m.vertices[m.indices[t]].position, &b = m.vertices[m.indices[t + 1]].position,
                        &c = m.vertices[m.indices[t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) == 0.0f) continue;
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(glm::length(m.vertices[m.indices[t + size_t(k)]].normal - glm::normalize(n)), 0.0f, 1e-5f);
    }
}

TEST(BuiltinMeshes, FitCentresAndScalesIntoTheUnitSphere) {
    MeshData m = makeCube();
    for (Vertex& v : m.vertices) v.position = v.position * 3.0f + glm::vec3(10, 0, 0);
    fitToUnitSphere(m);
    float r = 0.0f;
    glm::vec3 sum(0.0f);
    for (const Vertex& v : m.vertices) {
        r = std::max(r, glm::length(v.position));
        sum += v.position;
    }
    EXPECT_NEAR(r, 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(sum), 0.0f, 1e-4f);
}

TEST(BuiltinMeshes, UnknownNameIsNotABuiltin) {
    EXPECT_FALSE(makeBuiltinMesh("teapot", 8).has_value());
}

// Issue #24: the course's own meshes are clean examples for the mesh inspector: closed (no boundary
// edge), manifold, no zero-area triangle; what is duplicated is a seam, named as such. The sizes the
// scene memory budget charges before building are what is built.
TEST(BuiltinMeshes, TheParametricMeshesAreClosedAndClean) {
    for (const char* name : {"sphere", "torus", "cylinder"}) {
        for (int res : {3, 16, 64}) {
            SCOPED_TRACE(std::string(name) + " at " + std::to_string(res));
            const MeshData m = *makeBuiltinMesh(name, res);
            const MeshReport r = analyzeMesh(m);
            EXPECT_EQ(r.boundary_edges, 0u);
            EXPECT_EQ(r.non_manifold_edges, 0u);
            EXPECT_EQ(r.degenerate_triangles, 0u);
            EXPECT_EQ(r.uv_seam_vertices, r.duplicated_positions) << "every duplicated vertex is a seam";
            const MeshSize size = *builtinMeshSize(name, res);
            EXPECT_EQ(size.vertices, m.vertices.size());
            EXPECT_EQ(size.triangles, m.triangleCount());
        }
    }
    // The sphere: its seam (res - 1 vertices between the poles) and each pole's res extra copies.
    const MeshReport sphere = analyzeMesh(makeSphere(64));
    EXPECT_EQ(sphere.duplicated_positions, 63u + 2u * 64u);
    EXPECT_EQ(sphere.normal_seam_vertices, 0u);
    // Euler: a closed surface of genus 0 has V - E + F = 2 (positions, edges, triangles).
    EXPECT_EQ(long(sphere.vertices - sphere.duplicated_positions) - long(sphere.edges) + long(sphere.triangles), 2);
}

}  // namespace
}  // namespace sp
