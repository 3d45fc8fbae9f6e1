// Import breadth, measured: every model file of Debian's assimp-testmodels in
// the OBJ, PLY, STL, OFF, glTF2, FBX, Collada (DAE) and 3DS folders rendered
// headless. Each format's summary (loaded, refused with a message, crashed)
// is asserted to be the one docs/models.md lists: a file that stops loading,
// or starts to, changes the table and fails here.
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;
const std::string kModels = "/usr/share/assimp/models";

struct Format {
    std::string folder;
    std::vector<std::string> extensions;
    int loaded, refused;  // docs/models.md, "Measured on assimp-testmodels"
};

const std::vector<Format>& formats() {
    static const std::vector<Format> kFormats = {
        {"OBJ", {".obj"}, 22, 0},        {"PLY", {".ply"}, 7, 1},   {"STL", {".stl"}, 8, 0},
        {"OFF", {".off"}, 3, 0},         {"glTF2", {".gltf", ".glb"}, 32, 14},
        {"FBX", {".fbx"}, 18, 1},        {"Collada", {".dae"}, 24, 1}, {"3DS", {".3ds"}, 9, 0},
    };
    return kFormats;
}

void PrintTo(const Format& f, std::ostream* os) { *os << f.folder; }

class ImportBreadth : public ::testing::TestWithParam<Format> {};

TEST_P(ImportBreadth, EveryFileLoadsOrIsRefusedWithAMessage) {
    const Format& f = GetParam();
    ASSERT_TRUE(fs::is_directory(kModels + "/" + f.folder)) << "assimp-testmodels missing (scripts/setup.sh installs it)";
    std::vector<std::string> files;
    for (auto& e : fs::recursive_directory_iterator(kModels + "/" + f.folder)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (e.is_regular_file() && std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end())
            files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    const std::string dir = scratchDir("breadth_" + f.folder);
    int loaded = 0, refused = 0, crashed = 0;
    std::string refusals;
    for (const std::string& file : files) {
        std::string escaped;
        for (char c : file) escaped += (c == '\\' || c == '"') ? std::string("\\") + c : std::string(1, c);
        const std::string preset =
            writeFile(dir, "model.toml", "[mesh]\nsource = \"" + escaped + "\"\n[output]\nwidth = 64\nheight = 48\n");
        MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", preset, "--out", dir + "/model.png"}, 60);
        if (r.exit_code == 0) {
            ++loaded;
        } else if (r.exit_code == 2 && !r.killed && !r.signalled) {
            ++refused;
            // The message names the preset key and the file, and says why.
            const std::string first = r.err.substr(0, r.err.find('\n'));
            EXPECT_EQ(first.rfind(preset + ":2:10: mesh.source: " + file + ": ", 0), 0u) << first;
            refusals += "\n  " + fs::path(file).filename().string() + ": " + first.substr(first.rfind(": ") + 2);
        } else {
            ++crashed;
            ADD_FAILURE() << file << ": exit " << r.exit_code << (r.killed ? " (hung)" : "") << "\n" << r.err;
        }
    }
    std::cout << f.folder << ": " << files.size() << " files, " << loaded << " loaded, " << refused
              << " refused, " << crashed << " crashed" << refusals << "\n";
    EXPECT_EQ(crashed, 0);
    EXPECT_EQ(loaded, f.loaded) << "the table in docs/models.md changed";
    EXPECT_EQ(refused, f.refused) << "the table in docs/models.md changed";
}

INSTANTIATE_TEST_SUITE_P(AssimpTestModels, ImportBreadth, ::testing::ValuesIn(formats()),
                         [](const auto& info) { return "in_" + info.param.folder; });

}  // namespace
}  // namespace sp::test
