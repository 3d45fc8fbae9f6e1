// The files of some folders with given extensions, sorted and without
// duplicates: presets for --all and the Presets panel, models for the Scene panel.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace sp {

// Regular files of `dirs` whose extension (".toml") is in `extensions`, as
// normalized paths in name order; folders that do not exist are skipped.
std::vector<std::string> listFiles(const std::vector<std::string>& dirs, const std::set<std::string>& extensions,
                                   bool recursive);

}  // namespace sp
