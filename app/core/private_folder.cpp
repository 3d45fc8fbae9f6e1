#include "core/private_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace sp {

namespace {
// A folder we may make ours in: an existing folder we can write to.
bool usable(const char* dir) {
    struct stat st {};
    return dir && *dir && ::stat(dir, &st) == 0 && S_ISDIR(st.st_mode) && ::access(dir, W_OK | X_OK) == 0;
}
}  // namespace

PrivateFolder::PrivateFolder(const std::string& purpose) {
    const char* base = std::getenv("XDG_RUNTIME_DIR");
    if (!usable(base)) base = std::getenv("TMPDIR");
    if (!usable(base)) base = "/tmp";
    std::string tmpl = std::string(base) + "/shader-playground-" + purpose + "-XXXXXX";
    if (!::mkdtemp(tmpl.data()))
        throw std::runtime_error("cannot make a private folder in " + std::string(base) + ": " + std::strerror(errno));
    path_ = tmpl;
}

PrivateFolder::~PrivateFolder() {
    if (keep_) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

}  // namespace sp
