// The playground's PLY and STL readers (io/ply_reader.h, io/stl_reader.h) against assimp's import of
// the same files: the same triangles (count, area, bounds), the same vertex attributes; and the
// hostile cases a reader of binary counts must refuse cheaply.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/ply_reader.h"
#include "io/stl_reader.h"

namespace fs = std::filesystem;
using namespace sp;

namespace {

double area(const MeshData& m) {
    double a = 0.0;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const glm::dvec3 p(m.vertices[m.indices[t]].position), q(m.vertices[m.indices[t + 1]].position),
            r(m.vertices[m.indices[t + 2]].position);
        a += 0.5 * glm::length(glm::cross(q - p, r - p));
    }
    return a;
}

glm::vec3 lowest(const MeshData& m) {
    glm::vec3 lo(INFINITY);
    for (uint32_t i : m.indices) lo = glm::min(lo, m.vertices[i].position);
    for (uint32_t i : m.point_indices) lo = glm::min(lo, m.vertices[i].position);
    return lo;
}

std::string write(const std::string& name, const std::string& bytes) {
    const fs::path d = fs::path(SP_TEST_OUTPUT_DIR) / "ply_reader";
    fs::create_directories(d);
    const std::string path = (d / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

std::string refusal(const std::string& path) {
    try {
        readPlyFile(path);
    } catch (const AssetError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(PlyReader, EveryPlyOfAssimpsTestModelsGivesAssimpsTriangles) {
    int n = 0;
    for (const auto& e : fs::directory_iterator("/usr/share/assimp/models/PLY")) {
        if (e.path().extension() != ".ply") continue;
        const std::string path = e.path().string();
        LoadedModel ours, theirs;
        try {
            theirs = importModelWithAssimp(path);
        } catch (const AssetError&) {
            continue;  // a file assimp cannot read is no reference
        }
        ASSERT_NO_THROW(ours = readPlyFile(path)) << path;
        EXPECT_EQ(ours.mesh.triangleCount(), theirs.mesh.triangleCount()) << path;
        EXPECT_NEAR(area(ours.mesh), area(theirs.mesh), 1e-4 * std::max(1.0, area(theirs.mesh))) << path;
        if (!theirs.mesh.indices.empty()) {
            const glm::vec3 a = lowest(ours.mesh), b = lowest(theirs.mesh);
            EXPECT_LT(glm::length(a - b), 1e-5f) << path;
        }
        EXPECT_EQ(ours.origin.uvs, theirs.origin.uvs) << path;
        EXPECT_EQ(ours.origin.colors, theirs.origin.colors) << path;
        ++n;
    }
    EXPECT_GE(n, 6);
}

TEST(PlyReader, TheThreeFormatsReadAlike) {
    const std::string header = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                               "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                               "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const std::string ascii = write("quad_ascii.ply", "ply\r\nformat ascii 1.0\r\ncomment a quad\n" + header +
                                                          "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 255 255 255\n"
                                                          "4 0 1 2 3\n");
    auto binary = [&](bool big) {
        std::string body;
        auto put = [&](const void* p, size_t n) {
            std::string b(static_cast<const char*>(p), n);
            if (big) std::reverse(b.begin(), b.end());
            body += b;
        };
        const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
        const unsigned char rgb[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
        for (int i = 0; i < 4; ++i) {
            for (float f : xyz[i]) put(&f, 4);
            body.append(reinterpret_cast<const char*>(rgb[i]), 3);
        }
        body += char(4);
        for (int32_t k : {0, 1, 2, 3}) put(&k, 4);
        return write(big ? "quad_big.ply" : "quad_little.ply",
                     std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") + " 1.0\n" + header + body);
    };
    const LoadedModel a = readPlyFile(ascii), l = readPlyFile(binary(false)), b = readPlyFile(binary(true));
    for (const LoadedModel* m : {&a, &l, &b}) {
        EXPECT_EQ(m->mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));  // fanned from corner 0
        ASSERT_EQ(m->mesh.vertices.size(), 4u);
        EXPECT_EQ(m->mesh.vertices[2].position, glm::vec3(1, 1, 0));
        EXPECT_EQ(m->mesh.vertices[1].color, glm::vec3(0, 1, 0));
        EXPECT_TRUE(m->origin.colors);
        EXPECT_FALSE(m->origin.normals);
        EXPECT_NEAR(m->mesh.vertices[0].normal.z, 1.0f, 1e-6f);  // smooth normals from the faces
    }
}

TEST(PlyReader, CountsThatTheFileCannotHoldAreRefusedBeforeAllocating) {
    const std::string huge = write("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\n"
                                               "property float x\nproperty float y\nproperty float z\nend_header\n" +
                                                   std::string(120, '\0'));
    EXPECT_NE(refusal(huge).find("claims 2000000000 vertex elements, more than the 120 bytes"), std::string::npos)
        << refusal(huge);
    const std::string cut = write("cut.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                             "property float z\nend_header\n0 0 0 1 0 0 1 1" + std::string(12, ' '));
    EXPECT_NE(refusal(cut).find("the file ends inside its data"), std::string::npos) << refusal(cut);
    const std::string nohead = write("nohead.ply", "ply\nformat ascii 1.0\n" + std::string(100000, 'c'));
    EXPECT_NE(refusal(nohead).find("no end_header"), std::string::npos) << refusal(nohead);
    const std::string list = write("list.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                               "property float z\nelement face 1\nproperty list uint int vertex_indices\n"
                                               "end_header\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n");
    EXPECT_NE(refusal(list).find("at most 1024"), std::string::npos) << refusal(list);
}

TEST(PlyReader, FacesOnMissingOrNonFiniteVerticesAreSkippedAndCounted) {
    // Vertex 3 is not a number, vertex 4 beyond a float's range (an infinity, not undefined behaviour).
    const std::string path = write("bad_faces.ply", "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                                                    "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
                                                    "end_header\n0 0 0\n1 0 0\n0 1 0\nnan 0 0\n1e300 0 0\n3 0 1 2\n3 0 1 9\n3 0 1 3\n3 0 1 4\n");
    const LoadedModel m = readPlyFile(path);
    EXPECT_EQ(m.mesh.triangleCount(), 1u);
    ASSERT_FALSE(m.warnings.empty());
    EXPECT_NE(m.warnings[0].find("3 faces skipped"), std::string::npos) << m.warnings[0];
}

TEST(PlyReader, AFileWithoutFacesIsItsPoints) {
    const LoadedModel m = readPlyFile("/usr/share/assimp/models/PLY/points.ply");
    EXPECT_TRUE(m.mesh.indices.empty());
    EXPECT_EQ(m.mesh.point_indices.size(), 4u);
}

TEST(StlReader, EveryStlOfAssimpsTestModelsGivesAssimpsTriangles) {
    int n = 0;
    for (const auto& e : fs::directory_iterator("/usr/share/assimp/models/STL")) {
        const std::string path = e.path().string();
        if (!isStlFile(path)) continue;
        LoadedModel ours, theirs;
        try {
            theirs = importModelWithAssimp(path);
        } catch (const AssetError&) {
            continue;
        }
        ASSERT_NO_THROW(ours = readStlFile(path)) << path;
        EXPECT_EQ(ours.mesh.triangleCount(), theirs.mesh.triangleCount()) << path;
        EXPECT_NEAR(area(ours.mesh), area(theirs.mesh), 1e-4 * std::max(1.0, area(theirs.mesh))) << path;
        EXPECT_LT(glm::length(lowest(ours.mesh) - lowest(theirs.mesh)), 1e-4f) << path;
        ++n;
    }
    EXPECT_GE(n, 5);
}

TEST(StlReader, BinaryIsToldBySizeAndACountTheFileCannotHoldIsText) {
    // A binary file whose header starts with "solid", as some exporters write it.
    std::string bin = "solid but binary" + std::string(64, ' ');
    const uint32_t count = 1;
    bin.append(reinterpret_cast<const char*>(&count), 4);
    const float tri[12] = {0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 2, 0};  // a zero normal: the triangle's own
    bin.append(reinterpret_cast<const char*>(tri), sizeof tri);
    bin += std::string(2, '\0');
    const LoadedModel m = readStlFile(write("solid_binary.stl", bin));
    ASSERT_EQ(m.mesh.triangleCount(), 1u);
    EXPECT_EQ(m.mesh.vertices[1].position, glm::vec3(2, 0, 0));
    EXPECT_EQ(m.mesh.vertices[0].normal, glm::vec3(0, 0, 1));
    // A count of 2^32 - 1 in a 134-byte file: not binary, and not text either.
    std::string lie = std::string(80, 'x');
    const uint32_t huge = 0xffffffffu;
    lie.append(reinterpret_cast<const char*>(&huge), 4);
    lie += std::string(50, '\0');
    try {
        readStlFile(write("lie.stl", lie));
        FAIL();
    } catch (const AssetError& e) {
        EXPECT_NE(std::string(e.what()).find("not an STL file"), std::string::npos) << e.what();
    }
}

// glTF is indexed already: assimp's joining of identical vertices (2.3 s and 900 MB of a 3M-triangle
// file) is not asked for, so a file's vertices stay as it indexes them, duplicates included.
TEST(GltfImport, VerticesStayAsTheFileIndexesThem) {
    // Two triangles over four vertices, of which vertex 3 repeats vertex 0's position.
    std::string bin;
    const float pos[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0};
    const uint16_t idx[6] = {0, 1, 2, 3, 2, 1};
    bin.append(reinterpret_cast<const char*>(pos), sizeof pos);
    bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
    write("quad.bin", bin);
    const std::string gltf = write("quad.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
 "buffers": [{"byteLength": 60, "uri": "quad.bin"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}]})");
    const LoadedModel m = importModelInProcess(gltf);
    EXPECT_EQ(m.mesh.vertices.size(), 4u);
    EXPECT_EQ(m.mesh.triangleCount(), 2u);
}
