#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace sp {

namespace {
std::runtime_error osError(const std::string& what, const std::string& path) {
    return std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}
}  // namespace

void writeFileAtomically(const std::string& path, std::string_view bytes) {
    namespace fs = std::filesystem;
    fs::path target(path);
    fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    // A leading '.' and a '.tmp-' infix so that file watchers can ignore it.
    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    int fd = ::mkstemp(tmpl.data());
    if (fd < 0) throw osError("cannot create a temporary file for", path);
    const char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            auto err = osError("cannot write", tmpl);
            ::close(fd);
            ::unlink(tmpl.c_str());
            throw err;
        }
        p += n;
        left -= static_cast<size_t>(n);
    }
    // mkstemp creates 0600; a written preset or image should be as readable as any file.
    ::fchmod(fd, 0644);
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        auto err = osError("cannot flush", tmpl);
        ::unlink(tmpl.c_str());
        throw err;
    }
    if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
        auto err = osError("cannot rename the temporary file over", path);
        ::unlink(tmpl.c_str());
        throw err;
    }
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw osError("cannot open", path);
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw osError("cannot read", path);
    return ss.str();
}

}  // namespace sp
