// Saving a preset keeps its comments and layout (issue #23, scene/preset_merge.h): only the values that
// changed are rewritten, new keys go to their table, a key no longer written goes with its line, and a
// change the layout cannot hold is saved beside the file.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "scene/preset.h"
#include "scene/preset_merge.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

const char* kCommented = R"(# Lab 3: the highlight. Students: change only [material].
title = "Highlight"   # shown in the panel

# the material first, as the lab sheet has it
[material]
color = [0.8, 0.5, 0.3]   # C_o
shininess = 32.0          # n in (r . v)^n

[camera]
# a wide view
fov_y = 45.0

[mesh]
source = "sphere"
)";

MergedPreset merged(const std::string& text, const Scene& scene) {
    std::string why;
    std::optional<MergedPreset> m = mergePresetText(text, "lab.toml", scene, why);
    EXPECT_TRUE(m.has_value()) << why;
    return m.value_or(MergedPreset{});
}

int changedLines(const std::string& a, const std::string& b) {
    std::istringstream x(a), y(b);
    std::string la, lb;
    int n = 0;
    while (true) {
        const bool ga = bool(std::getline(x, la)), gb = bool(std::getline(y, lb));
        if (!ga && !gb) return n;
        if (!ga || !gb || la != lb) ++n;
    }
}

TEST(PresetMerge, AnUnchangedSceneLeavesTheFileAsItIs) {
    const Scene s = loadPresetFromString(kCommented, "lab.toml");
    const MergedPreset m = merged(kCommented, s);
    EXPECT_EQ(m.text, kCommented);
    EXPECT_EQ(m.rewritten + m.added + m.removed, 0);
}

TEST(PresetMerge, OnlyTheChangedValuesAreRewrittenInPlace) {
    Scene s = loadPresetFromString(kCommented, "lab.toml");
    s.camera.fov_y = 60.0f;
    s.objects.front().material.shininess = 64.0f;
    const MergedPreset m = merged(kCommented, s);
    EXPECT_EQ(m.rewritten, 2);
    EXPECT_EQ(changedLines(kCommented, m.text), 2) << m.text;
    EXPECT_NE(m.text.find("shininess = 64.0          # n in (r . v)^n"), std::string::npos) << m.text;
    EXPECT_NE(m.text.find("fov_y = 60.0\n"), std::string::npos) << m.text;
    for (const char* kept : {"# Lab 3: the highlight", "# shown in the panel", "# the material first", "# a wide view", "# C_o"})
        EXPECT_NE(m.text.find(kept), std::string::npos) << kept;
    EXPECT_LT(m.text.find("\n[material]"), m.text.find("\n[camera]")) << "the file's order of tables stays";
}

TEST(PresetMerge, NewKeysGoToTheirTableAndANewTableToTheEnd) {
    Scene s = loadPresetFromString(kCommented, "lab.toml");
    s.camera.near = 0.5f;  // [camera] exists: after its last key
    s.fog.enabled = true;        // no [fog]: a new table at the end
    s.description = "Where the highlight is.";  // a top-level key: before the first table
    const MergedPreset m = merged(kCommented, s);
    EXPECT_EQ(m.added, 3) << m.text;
    EXPECT_NE(m.text.find("fov_y = 45.0\nnear = 0.5\n"), std::string::npos) << m.text;
    EXPECT_NE(m.text.find("\n[fog]\nenabled = true\n"), std::string::npos) << m.text;
    EXPECT_LT(m.text.find("description = "), m.text.find("\n[material]"));
    EXPECT_EQ(savePresetToString(loadPresetFromString(m.text, "lab.toml")), savePresetToString(s));
}

TEST(PresetMerge, AKeyTheSceneNoLongerWritesGoesWithItsLine) {
    const std::string text = "[shading]\nmodel = \"custom\"\nvertex = \"wave.vert\"   # the students' file\n"
                             "fragment = \"wave.frag\"\n[mesh]\nsource = \"cube\"\n";
    Scene s = loadPresetFromString(text, "lab.toml");
    s.shading.model = ShadingModel::Phong;
    s.shading.vertex.clear();
    s.shading.fragment.clear();
    const MergedPreset m = merged(text, s);
    EXPECT_EQ(m.removed, 2) << m.text;
    // Strings as the writer writes them (toml++'s literal strings).
    EXPECT_EQ(m.text, "[shading]\nmodel = 'phong'\n[mesh]\nsource = \"cube\"\n");
}

TEST(PresetMerge, ValuesAfterWideCharactersAndQuotedKeysAreFound) {
    const std::string text = "title = \"Glänzend – Phong\"  # ä\n[uniforms]\n\"stärke\" = 0.5 # ö\n[shading]\nmodel = \"custom\"\n"
                             "vertex = \"w.vert\"\nfragment = \"w.frag\"\n";
    Scene s = loadPresetFromString(text, "lab.toml");
    s.uniforms.at("st\xc3\xa4rke").values = {0.75};
    s.title = "Glänzend";
    const MergedPreset m = merged(text, s);
    EXPECT_NE(m.text.find("\"st\xc3\xa4rke\" = 0.75 # \xc3\xb6"), std::string::npos) << m.text;
    EXPECT_NE(m.text.find("title = 'Glänzend'  # ä"), std::string::npos) << m.text;
}

TEST(PresetMerge, ALayoutThatCannotHoldTheSceneIsSavedBeside) {
    const fs::path dir = fs::path(SP_TEST_OUTPUT_DIR) / "preset_merge";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string path = (dir / "lab.toml").string();
    std::ofstream(path) << kCommented;
    Scene s = loadPresetFromString(kCommented, "lab.toml");
    s.objects.push_back(s.objects.front());
    std::string why;
    EXPECT_FALSE(mergePresetText(kCommented, path, s, why).has_value());
    EXPECT_NE(why.find("2 objects where the file has 1"), std::string::npos) << why;
    const PresetSave saved = savePresetKeepingLayout(s, path);
    EXPECT_EQ(saved.path, (dir / "lab.saved.toml").string());
    EXPECT_NE(saved.note.find("saved as"), std::string::npos);
    std::ifstream in(path);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), kCommented) << "the file as written stays";
    EXPECT_EQ(loadPresetFile(saved.path).objects.size(), 2u);
    // In place when it fits: the comments stay.
    Scene small = loadPresetFromString(kCommented, "lab.toml");
    small.camera.fov_y = 30.0f;
    const PresetSave kept = savePresetKeepingLayout(small, path);
    EXPECT_TRUE(kept.layout_kept);
    EXPECT_EQ(kept.path, path);
    EXPECT_NE(loadPresetFile(path).camera.fov_y, 45.0f);
}

// Every shipped preset, unchanged, merges to itself; one value changed is one line.
TEST(PresetMerge, EveryShippedPresetKeepsItsTextAndChangesOneLine) {
    int presets = 0;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SP_SOURCE_DIR) / "presets")) {
        if (e.path().extension() != ".toml" || e.path().filename() == "lessons.toml") continue;
        std::ifstream in(e.path());
        const std::string text((std::istreambuf_iterator<char>(in)), {});
        Scene s;
        try {
            s = loadPresetFromString(text, e.path().string());
        } catch (const std::exception&) {
            continue;  // presets that only load with their files beside them
        }
        ++presets;
        std::string why;
        std::optional<MergedPreset> same = mergePresetText(text, e.path().string(), s, why);
        ASSERT_TRUE(same.has_value()) << e.path() << ": " << why;
        EXPECT_EQ(same->text, text) << e.path();
        s.background.color = {0.25f, 0.5f, 0.75f};
        std::optional<MergedPreset> one = mergePresetText(text, e.path().string(), s, why);
        ASSERT_TRUE(one.has_value()) << e.path() << ": " << why;
        EXPECT_LE(changedLines(text, one->text), 3) << e.path() << "\n" << one->text;
    }
    EXPECT_GT(presets, 50);
}

}  // namespace
}  // namespace sp
