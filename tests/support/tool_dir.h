// A test's own scratch folder under the build tree, emptied when the test starts.
#pragma once

#include <filesystem>
#include <string>

#include "batch/json.h"
#include "test_support.h"

namespace sp::test {

struct ToolDir {
    std::string dir;
    explicit ToolDir(const std::string& name) : dir(scratchDir("test_tool/" + name)) {
        for (auto& e : std::filesystem::directory_iterator(dir)) std::filesystem::remove_all(e.path());
    }
    std::string preset(const std::string& name, const std::string& text) { return writeFile(dir, name, text); }
    std::string path(const std::string& name) const { return dir + "/" + name; }
};

inline json::Json readJson(const std::string& path) { return json::parse(readText(path)); }

}  // namespace sp::test
