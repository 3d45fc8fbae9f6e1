// The layers of docs/architecture.md, enforced: every `#include "folder/..."` and every
// third-party `#include <...>` under app/, and every target_link_libraries of app/*/CMakeLists.txt,
// must be an edge the document's table allows (as Chromium's checkdeps reads DEPS files).
// The checker is a set of plain functions so that the tests below can also feed it edges that
// must fail.
#include <gtest/gtest.h>

#include "source_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Layer {
    int rank = 0;
    std::set<std::string> may_include;  // other folders
    std::set<std::string> libraries;    // third-party libraries, by the names of the table
};

using Table = std::map<std::string, Layer>;

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t`");
    if (a == std::string::npos) return "";
    const size_t b = s.find_last_not_of(" \t`");
    return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(cur);
    return out;
}

std::set<std::string> nameList(const std::string& cell) {
    std::set<std::string> out;
    for (const std::string& part : split(cell, ',')) {
        const std::string n = trim(part);
        if (!n.empty() && n != "—" && n != "-") out.insert(n);
    }
    return out;
}

using sp::test::readSourceFile;

// The rows of the table in docs/architecture.md: | rank | `folder` | may include | libraries | owns |
Table parseTable(const std::string& markdown) {
    Table table;
    std::istringstream in(markdown);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("| ", 0) != 0) continue;
        const std::vector<std::string> cells = split(line, '|');
        if (cells.size() < 6) continue;
        const std::string rank = trim(cells[1]);
        if (rank.empty() || !std::all_of(rank.begin(), rank.end(), [](char c) { return c >= '0' && c <= '9'; }))
            continue;
        Layer layer;
        layer.rank = std::stoi(rank);
        layer.may_include = nameList(cells[3]);
        layer.libraries = nameList(cells[4]);
        table[trim(cells[2])] = layer;
    }
    return table;
}

// A third-party header's library, by its path; "" for the standard library, POSIX and the compiler's.
std::string libraryOf(const std::string& header) {
    static const std::vector<std::pair<std::string, std::string>> kPrefixes = {
        {"imgui", "imgui"},   {"backends/imgui", "imgui"}, {"GLFW/", "glfw"},        {"epoxy/", "epoxy"},
        {"EGL/", "epoxy"},    {"GL/", "epoxy"},            {"assimp/", "assimp"},    {"toml++/", "toml++"},
        {"CLI/", "CLI11"},    {"png.h", "libpng"},         {"zlib.h", "libpng"},     {"stb/", "stb"},
        {"stb_", "stb"},      {"nlohmann/", "nlohmann-json"}, {"glm/", "glm"},       {"embree3/", "embree"},
    };
    for (const auto& [prefix, library] : kPrefixes)
        if (header.rfind(prefix, 0) == 0) return library;
    return "";
}

// A CMake link item's library, by the names of the table; "" for one that is not third-party code.
std::string libraryOfLinkItem(const std::string& item) {
    static const std::map<std::string, std::string> kItems = {
        {"PkgConfig::IMGUI", "imgui"},   {"PkgConfig::GLFW", "glfw"},      {"PkgConfig::EPOXY", "epoxy"},
        {"PkgConfig::TOMLPP", "toml++"}, {"assimp::assimp", "assimp"},     {"PNG::PNG", "libpng"},
        {"${STB_LIBRARY}", "stb"},       {"CLI11::CLI11", "CLI11"},        {"glm::glm", "glm"},
        {"nlohmann_json::nlohmann_json", "nlohmann-json"},                 {"embree", "embree"},
    };
    const auto it = kItems.find(item);
    return it == kItems.end() ? "" : it->second;
}

std::string allowedText(const std::string& folder, const Layer& layer) {
    std::string s;
    for (const std::string& f : layer.may_include) s += (s.empty() ? "" : ", ") + f;
    return folder + " may include " + (s.empty() ? "no other folder" : s);
}

// The violations of one source file's includes: "app/FOLDER/FILE:LINE: ..." each.
std::vector<std::string> checkIncludes(const Table& table, const std::string& folder, const std::string& name,
                                       const std::string& text) {
    std::vector<std::string> out;
    const auto self = table.find(folder);
    if (self == table.end()) return {"app/" + folder + "/" + name + ": folder " + folder + " has no row in docs/architecture.md"};
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        size_t i = line.find_first_not_of(" \t");
        if (i == std::string::npos || line[i] != '#') continue;
        i = line.find_first_not_of(" \t", i + 1);
        if (i == std::string::npos || line.compare(i, 7, "include") != 0) continue;
        i = line.find_first_not_of(" \t", i + 7);
        if (i == std::string::npos) continue;
        const char open = line[i];
        const char close = open == '"' ? '"' : open == '<' ? '>' : 0;
        const size_t end = close ? line.find(close, i + 1) : std::string::npos;
        if (end == std::string::npos) continue;
        const std::string header = line.substr(i + 1, end - i - 1);
        const std::string where = "app/" + folder + "/" + name + ":" + std::to_string(number) + ": ";
        if (open == '<') {
            const std::string library = libraryOf(header);
            if (!library.empty() && !self->second.libraries.count(library))
                out.push_back(where + folder + " may not use " + library + " (<" + header +
                              ">): docs/architecture.md gives it " +
                              (self->second.libraries.empty() ? std::string("none") : [&] {
                                  std::string s;
                                  for (const std::string& l : self->second.libraries) s += (s.empty() ? "" : ", ") + l;
                                  return s;
                              }()));
            continue;
        }
        const size_t slash = header.find('/');
        if (slash == std::string::npos) {
            out.push_back(where + "\"" + header + "\" names no folder: write #include \"folder/" + header + "\"");
            continue;
        }
        const std::string to = header.substr(0, slash);
        if (to == folder) continue;
        if (!table.count(to))
            out.push_back(where + "\"" + header + "\": folder " + to + " has no row in docs/architecture.md");
        else if (!self->second.may_include.count(to))
            out.push_back(where + folder + " may not include " + header + " (" + allowedText(folder, self->second) + ")");
    }
    return out;
}

// The violations of one folder's CMakeLists.txt: what its targets link. `owner` maps each sp_ target
// of app/ to its folder.
std::vector<std::string> checkLinks(const Table& table, const std::string& folder, const std::string& text,
                                    const std::map<std::string, std::string>& owner) {
    std::vector<std::string> out;
    const Layer& self = table.at(folder);
    size_t pos = 0;
    while ((pos = text.find("target_link_libraries(", pos)) != std::string::npos) {
        const int line = int(std::count(text.begin(), text.begin() + long(pos), '\n')) + 1;
        const size_t end = text.find(')', pos);
        std::istringstream items(text.substr(pos + 22, end - pos - 22));
        pos = end;
        std::string item;
        items >> item;  // the target itself
        const std::string where = "app/" + folder + "/CMakeLists.txt:" + std::to_string(line) + ": ";
        while (items >> item) {
            if (item == "PUBLIC" || item == "PRIVATE" || item == "INTERFACE" || item == "Threads::Threads") continue;
            if (item.rfind("sp_", 0) == 0) {
                const auto it = owner.find(item);
                if (it == owner.end())
                    out.push_back(where + item + " is no target of app/");
                else if (it->second != folder && !self.may_include.count(it->second))
                    out.push_back(where + "links " + item + " of " + it->second + " (" + allowedText(folder, self) + ")");
                continue;
            }
            const std::string library = libraryOfLinkItem(item);
            if (library.empty())
                out.push_back(where + "links " + item + ", which docs/architecture.md does not know");
            else if (!self.libraries.count(library))
                out.push_back(where + folder + " may not link " + library + " (" + item + ")");
        }
    }
    return out;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

const fs::path kRoot = SP_SOURCE_DIR;

Table projectTable() { return parseTable(readSourceFile(kRoot / "docs" / "architecture.md")); }

std::vector<std::string> appFolders() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(kRoot / "app"))
        if (e.is_directory()) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::map<std::string, std::string> targetOwners() {
    std::map<std::string, std::string> owner;
    for (const std::string& folder : appFolders()) {
        const std::string text = readSourceFile(kRoot / "app" / folder / "CMakeLists.txt");
        size_t pos = 0;
        while ((pos = text.find("add_library(", pos)) != std::string::npos) {
            std::istringstream in(text.substr(pos + 12, 80));
            std::string name;
            in >> name;
            owner[name] = folder;
            pos += 12;
        }
    }
    return owner;
}

}  // namespace

TEST(Layering, TheTableHasARowForEveryFolderAndRunsDownward) {
    const Table table = projectTable();
    ASSERT_GE(table.size(), 10u) << "docs/architecture.md's layer table was not found";
    const std::vector<std::string> folders = appFolders();
    for (const std::string& f : folders) EXPECT_TRUE(table.count(f)) << "app/" << f << " has no row in docs/architecture.md";
    for (const auto& [folder, layer] : table) {
        EXPECT_TRUE(std::count(folders.begin(), folders.end(), folder)) << folder << " is in the table but not in app/";
        for (const std::string& to : layer.may_include) {
            ASSERT_TRUE(table.count(to)) << folder << " may include " << to << ", which has no row";
            // Only lower ranks: the graph cannot have a cycle, and peers never see each other.
            EXPECT_LT(table.at(to).rank, layer.rank) << folder << " may include " << to << " of the same or a higher rank";
        }
    }
}

TEST(Layering, EveryIncludeUnderAppIsAnEdgeTheTableAllows) {
    const Table table = projectTable();
    std::vector<std::string> violations;
    size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(kRoot / "app")) {
        if (!e.is_regular_file()) continue;
        const std::string ext = e.path().extension().string();
        if (ext != ".h" && ext != ".cpp") continue;
        const fs::path rel = fs::relative(e.path(), kRoot / "app");
        ASSERT_NE(rel.parent_path(), fs::path()) << "app/" << rel.string() << " is in no folder (no layer)";
        const std::string folder = rel.begin()->string();
        const std::string name = fs::relative(e.path(), kRoot / "app" / folder).string();
        for (const std::string& v : checkIncludes(table, folder, name, readSourceFile(e.path()))) violations.push_back(v);
        ++files;
    }
    EXPECT_GT(files, 100u);
    EXPECT_TRUE(violations.empty()) << joined(violations);
}

TEST(Layering, EveryFolderIsATargetThatLinksOnlyWhatTheTableAllows) {
    const Table table = projectTable();
    const std::map<std::string, std::string> owner = targetOwners();
    std::vector<std::string> violations;
    for (const std::string& folder : appFolders()) {
        const fs::path cmake = kRoot / "app" / folder / "CMakeLists.txt";
        ASSERT_TRUE(fs::exists(cmake)) << "app/" << folder << " has no CMakeLists.txt of its own";
        EXPECT_TRUE(std::any_of(owner.begin(), owner.end(), [&](const auto& kv) { return kv.second == folder; }))
            << "app/" << folder << "/CMakeLists.txt declares no library";
        if (table.count(folder))
            for (const std::string& v : checkLinks(table, folder, readSourceFile(cmake), owner)) violations.push_back(v);
    }
    EXPECT_TRUE(violations.empty()) << joined(violations);
    // The GL library needs no file format: neither assimp nor libpng reaches it.
    const std::string gl = readSourceFile(kRoot / "app" / "gl" / "CMakeLists.txt");
    EXPECT_EQ(gl.find("sp_io"), std::string::npos);
    EXPECT_EQ(gl.find("assimp"), std::string::npos);
}

// The checker itself: the edges the layers forbid are caught, with file and line.
TEST(Layering, TheCheckerNamesAForbiddenEdgeWithItsFileAndLine) {
    const Table table = parseTable(
        "| rank | folder | may include | libraries | owns |\n| --- | --- | --- | --- | --- |\n"
        "| 0 | `core` | — | — | x |\n| 1 | `render` | core | epoxy | x |\n| 2 | `inspect` | core, render | glm | x |\n");
    ASSERT_EQ(table.size(), 3u);
    EXPECT_EQ(table.at("inspect").may_include, (std::set<std::string>{"core", "render"}));

    const std::string render_h = "// #include \"inspect/in_a_comment.h\"\n#include <vector>\n#include \"render/x.h\"\n"
                                 "#include \"core/y.h\"\n  #  include \"inspect/probe.h\"\n#include <imgui.h>\n";
    const std::vector<std::string> v = checkIncludes(table, "render", "renderer.h", render_h);
    ASSERT_EQ(v.size(), 2u) << joined(v);
    EXPECT_EQ(v[0], "app/render/renderer.h:5: render may not include inspect/probe.h (render may include core)");
    EXPECT_EQ(v[1].rfind("app/render/renderer.h:6: render may not use imgui", 0), 0u) << v[1];

    EXPECT_TRUE(checkIncludes(table, "inspect", "f.cpp", "#include \"render/probe.h\"\n#include <glm/glm.hpp>\n").empty());
    const std::vector<std::string> bare = checkIncludes(table, "core", "a.cpp", "#include \"b.h\"\n#include \"ui/c.h\"\n");
    ASSERT_EQ(bare.size(), 2u);
    EXPECT_NE(bare[0].find("names no folder"), std::string::npos);
    EXPECT_NE(bare[1].find("folder ui has no row"), std::string::npos);

    const std::map<std::string, std::string> owner = {{"sp_core", "core"}, {"sp_render", "render"}, {"sp_inspect", "inspect"}};
    const std::vector<std::string> links = checkLinks(
        table, "render", "add_library(sp_render x.cpp)\n\ntarget_link_libraries(sp_render PUBLIC sp_core\n  sp_inspect PRIVATE assimp::assimp)\n",
        owner);
    ASSERT_EQ(links.size(), 2u) << joined(links);
    EXPECT_EQ(links[0], "app/render/CMakeLists.txt:3: links sp_inspect of inspect (render may include core)");
    EXPECT_EQ(links[1], "app/render/CMakeLists.txt:3: render may not link assimp (assimp::assimp)");
}
