#include "core/file_identity.h"

#include <sys/stat.h>

#include <filesystem>

namespace sp {

namespace fs = std::filesystem;

FileIdentity identify(const std::string& path) {
    FileIdentity id;
    std::error_code ec;
    // weakly_canonical resolves the links of the part that exists and normalizes the rest.
    fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec) p = fs::absolute(path, ec).lexically_normal();
    id.canonical = p.string();
    while (id.canonical.size() > 1 && id.canonical.back() == '/') id.canonical.pop_back();
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        id.exists = true;
        id.device = st.st_dev;
        id.inode = st.st_ino;
        id.folder = S_ISDIR(st.st_mode);
    }
    return id;
}

bool sameFile(const FileIdentity& a, const FileIdentity& b) {
    if (a.exists && b.exists) return a.device == b.device && a.inode == b.inode;
    return a.canonical == b.canonical;
}

bool within(const FileIdentity& file, const FileIdentity& folder) {
    if (sameFile(file, folder)) return true;
    const std::string& f = file.canonical;
    const std::string& d = folder.canonical;
    if (d == "/") return true;
    return f.size() > d.size() && f.compare(0, d.size(), d) == 0 && f[d.size()] == '/';
}

}  // namespace sp
