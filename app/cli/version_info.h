// The program's version: CMake's project(VERSION), and the git revision it
// was built from (generated at build time by cmake/version_info.cmake; ""
// when built outside a git checkout, as from a release tarball).
#pragma once

#include <string>

namespace sp {

const char* projectVersion();
const char* gitRevision();

// "0.1 (git 2238f2c1a0)", or "0.1" without a revision.
inline std::string versionString() {
    const std::string rev = gitRevision();
    return std::string(projectVersion()) + (rev.empty() ? "" : " (git " + rev + ")");
}

}  // namespace sp
