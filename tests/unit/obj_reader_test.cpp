// The playground's own OBJ reader (io/obj_reader.h) on small texts whose
// answer is known: corners to vertices, negative and forward indices,
// polygons, lines and points, colours, continuations, bad faces, MTL.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/obj_reader.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

LoadedModel read(const std::string& text, const std::string& name = "t.obj") { return readObjText(text, name); }

TEST(ObjReader, EachDistinctCornerIsOneVertex) {
    // Two triangles sharing an edge, the shared corners written the same: 4 vertices.
    LoadedModel m = read("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                         "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    EXPECT_EQ(m.mesh.vertices.size(), 4u);
    EXPECT_EQ(m.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(m.mesh.vertices[2].uv, glm::vec2(1, 1));
    EXPECT_TRUE(m.origin.uvs);
    EXPECT_FALSE(m.origin.normals);  // computed: smooth, +Z here
    EXPECT_NEAR(m.mesh.vertices[0].normal.z, 1.0f, 1e-6f);
    // The same position with another UV is another vertex (a seam).
    m = read("v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0.5 0.5\nf 1/1 2/2 3/3\nf 1/4 3/3 2/2\n");
    EXPECT_EQ(m.mesh.vertices.size(), 4u);
}

TEST(ObjReader, NegativeIndicesCountBackAndForwardOnesResolveAtTheEnd) {
    LoadedModel m = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nf 4 5 6\nv 0 0 1\nv 1 0 1\nv 0 1 1\n");
    ASSERT_EQ(m.mesh.triangleCount(), 2u);
    EXPECT_EQ(m.mesh.vertices[m.mesh.indices[3]].position, glm::vec3(0, 0, 1));
}

TEST(ObjReader, PolygonsAreEarClippedInsideTheirOutline) {
    // An L-shaped hexagon (concave at (1,1)): 4 triangles, none covering the missing square's centre.
    LoadedModel m = read("v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n");
    ASSERT_EQ(m.mesh.triangleCount(), 4u);
    const glm::vec2 outside(1.5f, 1.5f);
    double area = 0.0;
    for (size_t t = 0; t < m.mesh.indices.size(); t += 3) {
        glm::vec2 a(m.mesh.vertices[m.mesh.indices[t]].position), b(m.mesh.vertices[m.mesh.indices[t + 1]].position),
            c(m.mesh.vertices[m.mesh.indices[t + 2]].position);
        auto cross = [](glm::vec2 p, glm::vec2 q, glm::vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
        const float w = cross(a, b, c);
        EXPECT_GT(w, 0.0f) << "triangle " << t / 3 << " is not counter-clockwise";
        area += 0.5 * w;
        EXPECT_FALSE(cross(a, b, outside) > 0 && cross(b, c, outside) > 0 && cross(c, a, outside) > 0);
    }
    EXPECT_NEAR(area, 3.0, 1e-5);
}

TEST(ObjReader, LinesPointsColoursAndContinuations) {
    LoadedModel m = read("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\nl 1 2 \\\n 3\np 1 3\n");
    EXPECT_EQ(m.mesh.indices.size(), 0u);
    EXPECT_EQ(m.mesh.line_indices.size(), 4u);  // 1-2, 2-3: the continued line is one statement
    EXPECT_EQ(m.mesh.point_indices.size(), 2u);
    EXPECT_TRUE(m.origin.colors);
    EXPECT_EQ(m.mesh.vertices[m.mesh.line_indices[1]].color, glm::vec3(0, 1, 0));
    ASSERT_FALSE(m.warnings.empty());
    EXPECT_NE(m.warnings.back().find("contains no triangles"), std::string::npos);
}

TEST(ObjReader, BadFacesAreSkippedAndCounted) {
    LoadedModel m = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nf 1 2 3\nf 1 2 9\nf 0 1 2\nf 1 2 4\nf 1 x 3\n");
    EXPECT_EQ(m.mesh.triangleCount(), 1u);
    bool counted = false;
    for (const auto& w : m.warnings) counted |= w.find("4 faces skipped") != std::string::npos;
    EXPECT_TRUE(counted) << (m.warnings.empty() ? "" : m.warnings[0]);
    EXPECT_THROW(read("# only a comment\n\ng group\n"), AssetError);  // nothing to draw
    EXPECT_EQ(read("v 0 0 0\nv 1 1 1\n").mesh.point_indices.size(), 2u);  // vertices alone: a point cloud
}

TEST(ObjReader, MaterialsByUsemtlFromTheMtlBesideIt) {
    const fs::path dir = fs::temp_directory_path() / "sp_obj_reader_test";
    fs::create_directories(dir);
    std::ofstream(dir / "m.mtl") << "newmtl Red\nKd 1 0 0\nKa 0.5 0.5 0.5\nNs 0\nnewmtl Tex\nKd 0.2 0.2 0.2\n"
                                    "map_Kd -s 1 1 1 -bm 0.5 my tex.png\nbump -bm 2 bump.png\n";
    LoadedModel m = read("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl Tex\nf 1 2 3\nusemtl Red\nf 3 2 1\n",
                         (dir / "q.obj").string());
    ASSERT_EQ(m.mesh.parts.size(), 2u);
    ASSERT_EQ(m.materials.size(), 2u);
    const FileMaterial& tex = m.materials[m.mesh.parts[0].material];
    const FileMaterial& red = m.materials[m.mesh.parts[1].material];
    EXPECT_EQ(tex.name, "Tex");
    EXPECT_EQ(tex.diffuse_map, (dir / "my tex.png").string());  // options skipped, spaces kept
    EXPECT_EQ(tex.normal_map, (dir / "bump.png").string());
    EXPECT_EQ(*tex.color, (Vec3{1, 1, 1}));  // with map_Kd the texture alone is the colour
    EXPECT_EQ(*red.color, (Vec3{1, 0, 0}));
    EXPECT_FLOAT_EQ(*red.ambient, 0.5f);
    EXPECT_FLOAT_EQ(*red.shininess, 1.0f);  // Ns 0 is at least 1
    EXPECT_EQ(m.mesh.parts[0].first, 0u);
    EXPECT_EQ(m.mesh.parts[1].first, 3u);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace sp
