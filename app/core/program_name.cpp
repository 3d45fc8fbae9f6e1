#include "core/program_name.h"

#include <cstring>

namespace sp {

namespace {
std::string& storedName() {
    static std::string name = "shader-playground";
    return name;
}
}  // namespace

void setProgramName(const char* argv0) {
    if (!argv0 || !*argv0) return;
    const char* slash = std::strrchr(argv0, '/');
    const std::string base = slash ? slash + 1 : argv0;
    // Bounded: argv[0] is whatever the caller chose.
    if (!base.empty()) storedName() = base.substr(0, 64);
}

const std::string& programName() { return storedName(); }

std::string programPrefix() { return programName() + ": "; }

}  // namespace sp
