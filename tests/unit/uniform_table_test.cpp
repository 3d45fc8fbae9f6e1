// The renderer's uniform table (render/uniform_table.h): one row per uniform, in the order of its ids,
// named as the GLSL names them, and listed in docs/custom_shaders.md exactly as the table says.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "source_file.h"

#include "render/uniform_table.h"

namespace sp {
namespace {

using sp::test::readSourceFile;

TEST(UniformTable, RowsAreUniqueAndEveryDrawRowSetsItsValue) {
    std::set<std::string> names;
    for (size_t i = 0; i < uniformTable().size(); ++i) {
        const UniformRow& r = uniformTable()[i];
        EXPECT_EQ(size_t(r.id), i);
        EXPECT_TRUE(names.insert(r.name).second) << r.name << " twice";
        EXPECT_EQ(r.pass == UniformPass::Draw, r.set != nullptr) << r.name;
        EXPECT_NE(std::string(r.meaning), "") << r.name;
        EXPECT_TRUE(isRendererUniform(r.name)) << r.name;
    }
    EXPECT_FALSE(isRendererUniform("amplitude"));
    EXPECT_FALSE(isRendererUniform("model_"));
}

// Every row's uniform (but those only custom shaders read) is declared under its name in some built-in shader, and every uniform a
// built-in shader declares is a row: a misspelt name on either side fails here, not silently.
TEST(UniformTable, TheBuiltInShadersDeclareEveryRowAndNoOther) {
    const std::string dir = std::string(SP_SOURCE_DIR) + "/shaders/";
    const char* files[] = {"flat.frag",   "flat.geom",    "gizmo.frag",        "gizmo.vert",  "gouraud.frag",
                           "gouraud.vert", "id.frag",     "instancing.glsl",   "lighting.glsl", "mesh.vert",
                           "normal_lines.frag", "normal_lines.geom", "phong.frag", "probe.glsl", "skybox.frag",
                           "skybox.vert", "surface.glsl", "textures.glsl",     "unlit.frag"};
    std::set<std::string> declared;
    for (const char* f : files) {
        std::istringstream in(readSourceFile(dir + f));
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream words(line);
            std::string first, type, name;
            words >> first >> type >> name;
            if (first != "uniform") continue;
            name = name.substr(0, name.find_first_of("[;"));
            declared.insert(name);
        }
    }
    ASSERT_GT(declared.size(), 20u);
    for (const UniformRow& r : uniformTable())
        EXPECT_EQ(declared.count(r.name), r.custom_only ? 0u : 1u)
            << r.name << (r.custom_only ? " is read by a built-in shader: not custom_only" : " is declared by no shader");
    for (const std::string& n : declared) EXPECT_TRUE(isRendererUniform(n)) << n << " is in no row of the table";
}

TEST(UniformTable, DocsListEveryUniform) {
    const std::string doc = readSourceFile(std::string(SP_SOURCE_DIR) + "/docs/custom_shaders.md");
    const std::string begin = "<!-- uniforms: generated from app/render/uniform_table.cpp -->\n",
                      end = "<!-- end of uniforms -->";
    const size_t a = doc.find(begin), b = doc.find(end);
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    const std::string listed = doc.substr(a + begin.size(), b - a - begin.size());
    // SP_UPDATE_DOCS=1 writes the table into the page instead (scripts/update_generated_docs.sh), on purpose only.
    if (const char* update = std::getenv("SP_UPDATE_DOCS"); update && std::string(update) == "1" &&
                                                               listed != uniformReferenceMarkdown()) {
        const std::string path = std::string(SP_SOURCE_DIR) + "/docs/custom_shaders.md";
        std::ofstream(path + ".new", std::ios::binary)
            << doc.substr(0, a + begin.size()) << uniformReferenceMarkdown() << doc.substr(b);
        std::filesystem::rename(path + ".new", path);
        return;
    }
    EXPECT_EQ(listed, uniformReferenceMarkdown()) << "docs/custom_shaders.md should hold, between the markers, what "
                                                     "scripts/update_generated_docs.sh writes:\n"
                                                  << uniformReferenceMarkdown();
}

}  // namespace
}  // namespace sp
