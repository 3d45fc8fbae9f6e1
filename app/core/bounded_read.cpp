#include "core/bounded_read.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sp {

namespace {

// The reason `st` is not a regular file, or "" when it is one.
std::string notRegular(const struct stat& st) {
    if (S_ISREG(st.st_mode)) return {};
    if (S_ISDIR(st.st_mode)) return "is a folder, not a file";
    if (S_ISFIFO(st.st_mode)) return "is a FIFO (named pipe), not a regular file";
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, not a regular file";
    if (S_ISSOCK(st.st_mode)) return "is a socket, not a regular file";
    return "is not a regular file";
}

std::string tooBig(size_t size, size_t cap) {
    return "is " + formatBytes(size) + "; the limit for this kind of file is " + formatBytes(cap);
}

struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::string formatBytes(size_t bytes) {
    if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
    if (bytes >= kMiB) return std::to_string(bytes / kMiB) + "." + std::to_string((bytes % kMiB) * 10 / kMiB) + " MiB";
    return std::to_string(bytes) + " bytes";
}

size_t checkRegularFile(const std::string& path, size_t cap) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw FileRefused(path, errno == ENOENT || errno == ENOTDIR ? "no such file"
                                                                    : std::string("cannot be read: ") + std::strerror(errno));
    if (std::string why = notRegular(st); !why.empty()) throw FileRefused(path, why);
    if (size_t(st.st_size) > cap) throw FileRefused(path, tooBig(size_t(st.st_size), cap));
    return size_t(st.st_size);
}

std::string readRegularFile(const std::string& path, size_t cap) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
    Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY)};
    if (f.fd < 0)
        throw FileRefused(path, errno == ENOENT || errno == ENOTDIR ? "no such file"
                                                                    : std::string("cannot be opened: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(f.fd, &st) != 0) throw FileRefused(path, std::string("cannot be read: ") + std::strerror(errno));
    if (std::string why = notRegular(st); !why.empty()) throw FileRefused(path, why);
    if (size_t(st.st_size) > cap) throw FileRefused(path, tooBig(size_t(st.st_size), cap));
    std::string out;
    out.resize(size_t(st.st_size) + 1);  // one byte more, to see a file that grew
    size_t got = 0;
    for (;;) {
        if (got == out.size()) {
            if (out.size() > cap) throw FileRefused(path, "grew past " + formatBytes(cap) + " while being read");
            out.resize(std::min(cap + 1, out.size() * 2));
        }
        ssize_t n = ::read(f.fd, out.data() + got, out.size() - got);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw FileRefused(path, std::string("cannot be read: ") + std::strerror(errno));
        }
        if (n == 0) break;
        got += size_t(n);
        if (got > cap) throw FileRefused(path, "grew past " + formatBytes(cap) + " while being read");
    }
    out.resize(got);
    return out;
}

}  // namespace sp
