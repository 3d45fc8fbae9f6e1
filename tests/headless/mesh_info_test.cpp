// The mesh inspector: `--mesh-info` prints counts, bounds and defects as JSON
// on stdout, on meshes written here whose answers are known by construction;
// [debug] normal_lines draws a segment per vertex.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

// The number after "key": in the JSON (the first one: the top-level fields of a one-object scene).
double jsonNumber(const std::string& json, const std::string& key) {
    const std::string k = "\"" + key + "\": ";
    const size_t at = json.find(k);
    if (at == std::string::npos) {
        ADD_FAILURE() << "no " << key << " in\n" << json;
        return -1;
    }
    return std::strtod(json.c_str() + at + k.size(), nullptr);
}

// The three numbers of "key": [x, y, z] inside "within": {...}.
std::vector<double> jsonVec3(const std::string& json, const std::string& within, const std::string& key) {
    size_t at = json.find("\"" + within + "\"");
    at = json.find("\"" + key + "\": [", at);
    std::vector<double> out;
    if (at == std::string::npos) return out;
    const char* p = json.c_str() + json.find('[', at) + 1;
    for (int i = 0; i < 3; ++i) {
        char* end = nullptr;
        out.push_back(std::strtod(p, &end));
        p = end + 1;
    }
    return out;
}

std::string jsonText(const std::string& json, const std::string& key) {
    const std::string k = "\"" + key + "\": ";
    const size_t at = json.find(k);
    if (at == std::string::npos) return {};
    return json.substr(at + k.size(), json.find_first_of(",\n", at + k.size()) - at - k.size());
}

const char* kCubeVertices = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n";
// The 12 triangles of the closed cube, outward.
const char* kCubeFaces =
    "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";

RunResult meshInfo(const std::string& name, const std::string& obj) {
    const std::string dir = scratchDir("mesh_info");
    const std::string file = writeFile(dir, name, obj);
    return runPlayground({"--mesh-info", file});
}

TEST(MeshInfo, AClosedCubeHasNoBoundaryAndItsBoundsInTheFilesUnits) {
    RunResult r = meshInfo("cube.obj", std::string(kCubeVertices) + kCubeFaces);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(jsonNumber(r.out, "vertices"), 8);
    EXPECT_EQ(jsonNumber(r.out, "triangles"), 12);
    EXPECT_EQ(jsonNumber(r.out, "edges"), 18);  // 12 cube edges + 6 face diagonals
    EXPECT_EQ(jsonNumber(r.out, "boundary_edges"), 0);
    EXPECT_EQ(jsonNumber(r.out, "non_manifold_edges"), 0);
    EXPECT_EQ(jsonNumber(r.out, "degenerate_triangles"), 0);
    EXPECT_EQ(jsonNumber(r.out, "duplicated_positions"), 0);
    EXPECT_EQ(jsonText(r.out, "from_file"), "{\"normals\": false");
    // Drawn fitted into the unit sphere, reported as the file has it.
    auto lo = jsonVec3(r.out, "bounding_box", "min"), hi = jsonVec3(r.out, "bounding_box", "max");
    ASSERT_EQ(lo.size(), 3u);
    ASSERT_EQ(hi.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(lo[size_t(i)], -1.0, 1e-5);
        EXPECT_NEAR(hi[size_t(i)], 1.0, 1e-5);
    }
    for (const char* phase : {"import", "normals", "tangents", "upload"})
        EXPECT_GE(jsonNumber(r.out, phase), 0.0) << phase;
    EXPECT_GT(jsonNumber(r.out, "load_seconds"), 0.0);
}

TEST(MeshInfo, AnOpenBoxHasFourBoundaryEdges) {
    std::string faces = kCubeFaces;
    faces = faces.substr(faces.find("f 5 6 7"));  // the -Z face's two triangles left out
    RunResult r = meshInfo("open.obj", std::string(kCubeVertices) + faces);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(jsonNumber(r.out, "triangles"), 10);
    EXPECT_EQ(jsonNumber(r.out, "boundary_edges"), 4);
    EXPECT_EQ(jsonNumber(r.out, "non_manifold_edges"), 0);
}

TEST(MeshInfo, AFinMakesOneNonManifoldEdgeAndACollapsedTriangleIsDegenerate) {
    // A third triangle on the edge 1-2 (v 9 sticks out below), and a triangle on three collinear points.
    RunResult r = meshInfo("fin.obj", std::string(kCubeVertices) + kCubeFaces +
                                          "v 0 -3 -1\nf 1 2 9\nv 3 0 0\nv 4 0 0\nv 5 0 0\nf 10 11 12\n");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(jsonNumber(r.out, "triangles"), 14);
    EXPECT_EQ(jsonNumber(r.out, "non_manifold_edges"), 1);
    EXPECT_EQ(jsonNumber(r.out, "degenerate_triangles"), 1);
    // The fin's two free sides, and the collapsed triangle's three sides, each on one triangle.
    EXPECT_EQ(jsonNumber(r.out, "boundary_edges"), 5);
}

TEST(MeshInfo, SplitVerticesAreDuplicatedPositionsNotHoles) {
    // The cube with one normal per face: 24 vertices at 8 positions, and what the file gave.
    std::string obj = kCubeVertices;
    // UVs by position (all equal UVs are dropped by assimp as invalid data).
    obj += "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\nvt 0 0\nvt 1 0\nvt 1 1\n";
    const int normal_of_face[] = {1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6};
    std::string faces = kCubeFaces;
    size_t line = 0, pos = 0;
    while ((pos = faces.find('\n', pos)) != std::string::npos) {
        const size_t start = faces.rfind('f', pos);
        std::string f = faces.substr(start, pos - start), out = "f";
        int a, b, c;
        std::sscanf(f.c_str(), "f %d %d %d", &a, &b, &c);
        const int n = normal_of_face[line++];
        for (int v : {a, b, c}) out += " " + std::to_string(v) + "/" + std::to_string(v % 3 + 1) + "/" + std::to_string(n);
        obj += out + "\n";
        ++pos;
    }
    RunResult r = meshInfo("split.obj", obj);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(jsonNumber(r.out, "vertices"), 24);
    EXPECT_EQ(jsonNumber(r.out, "duplicated_positions"), 16);
    EXPECT_EQ(jsonNumber(r.out, "boundary_edges"), 0);
    EXPECT_NE(r.out.find("\"from_file\": {\"normals\": true, \"uvs\": true, \"colors\": false}"), std::string::npos) << r.out;
}

TEST(MeshInfo, EveryObjectOfAPresetAndBadInputIsExitTwo) {
    const std::string dir = scratchDir("mesh_info_preset");
    writeFile(dir, "two.toml",
              "[[objects]]\nname = \"ball\"\n[objects.mesh]\nsource = \"sphere\"\nresolution = 8\n"
              "[[objects]]\nname = \"box\"\n[objects.mesh]\nsource = \"cube\"\n");
    RunResult r = runPlayground({"--headless", "--preset", dir + "/two.toml", "--mesh-info"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"object\": \"ball\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"object\": \"box\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"triangles\": 112"), std::string::npos) << r.out;  // 2 x 8^2 less the 2 x 8 on the poles
    EXPECT_NE(r.out.find("\"vertices\": 24"), std::string::npos) << r.out;
    r = runPlayground({"--mesh-info", dir + "/missing.obj"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("missing.obj"), std::string::npos) << r.err;
}

TEST(MeshInfo, NormalLinesDrawASegmentPerVertex) {
    const std::string preset = "[mesh]\nsource = \"sphere\"\nresolution = 8\n[output]\nwidth = 96\nheight = 96\n";
    Image off = render("normal_lines_off", preset);
    Image on = render("normal_lines_on", preset + "[debug]\nnormal_lines = 0.4\n");
    ASSERT_FALSE(off.empty());
    ASSERT_FALSE(on.empty());
    // Outside the sphere's silhouette the segments are the only thing drawn.
    int outside = 0;
    for (int y = 0; y < on.height; ++y)
        for (int x = 0; x < on.width; ++x)
            outside += glm::length(off.at(x, y) - glm::vec3(0.1f, 0.1f, 0.12f)) < 0.02f &&
                       glm::length(on.at(x, y) - off.at(x, y)) > 0.1f;
    EXPECT_GT(outside, 40);
}

}  // namespace
}  // namespace sp::test
