#include "core/tree_copy.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/bounded_read.h"

namespace sp {

namespace {

std::runtime_error osError(const std::string& what, const std::string& path) {
    return std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

// A descriptor closed with its owner.
struct Fd {
    int fd = -1;
    explicit Fd(int f) : fd(f) {}
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
};

std::string kindOf(mode_t mode) {
    if (S_ISLNK(mode)) return "a symbolic link (links are not followed)";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe), not a regular file";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device, not a regular file";
    if (S_ISSOCK(mode)) return "a socket, not a regular file";
    return "not a regular file";
}

class TreeCopier {
public:
    TreeCopier(const TreeCopyLimits& limits, CopiedTree& out) : limits_(limits), out_(out) {}

    // One folder: its entries sorted by name (the same order on every machine), files copied, folders
    // walked at depth + 1.
    void folder(int src, int dst, const std::string& rel, const std::string& dst_path, int depth) {
        for (const std::string& name : entries(src, rel)) {
            if (!out_.stopped.empty()) return;
            const std::string child = rel.empty() ? name : rel + "/" + name;
            if (++entries_ > limits_.max_entries) {
                out_.stopped = "more than " + std::to_string(limits_.max_entries) + " files and folders";
                return;
            }
            struct stat st {};
            if (::fstatat(src, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
                out_.skipped.push_back(child + ": " + std::strerror(errno));
                continue;
            }
            if (S_ISDIR(st.st_mode)) subfolder(src, dst, name, child, dst_path, depth);
            else if (S_ISREG(st.st_mode)) file(src, dst, name, child, dst_path);
            else out_.skipped.push_back(child + ": " + kindOf(st.st_mode));
        }
    }

private:
    std::vector<std::string> entries(int src, const std::string& rel) {
        const int fd = ::dup(src);
        if (fd < 0) throw osError("cannot list", rel.empty() ? std::string(".") : rel);
        DIR* dir = ::fdopendir(fd);
        if (!dir) {
            ::close(fd);
            throw osError("cannot list", rel);
        }
        std::vector<std::string> names;
        while (dirent* e = ::readdir(dir)) {
            const std::string name = e->d_name;
            if (name.empty() || name[0] == '.' || name == "__MACOSX") continue;
            names.push_back(name);
            if (names.size() > limits_.max_entries) break;  // the caller stops at the cap
        }
        ::closedir(dir);
        std::sort(names.begin(), names.end());
        return names;
    }

    void subfolder(int src, int dst, const std::string& name, const std::string& child, const std::string& dst_path,
                   int depth) {
        if (depth + 1 > limits_.max_depth) {
            out_.skipped.push_back(child + ": deeper than " + std::to_string(limits_.max_depth) + " folders");
            return;
        }
        const Fd from(::openat(src, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
        if (from.fd < 0) {
            out_.skipped.push_back(child + ": " + std::strerror(errno));
            return;
        }
        const std::string to_path = dst_path + "/" + name;
        if (::mkdirat(dst, name.c_str(), 0700) != 0) throw osError("cannot make the folder", to_path);
        const Fd to(::openat(dst, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
        if (to.fd < 0) throw osError("cannot open the folder", to_path);
        folder(from.fd, to.fd, child, to_path, depth + 1);
    }

    void file(int src, int dst, const std::string& name, const std::string& child, const std::string& dst_path) {
        // O_NONBLOCK: a FIFO swapped in since the fstatat does not block the open.
        const Fd in(::openat(src, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
        struct stat st {};
        if (in.fd < 0 || ::fstat(in.fd, &st) != 0) {
            out_.skipped.push_back(child + ": " + (in.fd < 0 && errno == ELOOP ? kindOf(S_IFLNK) : std::strerror(errno)));
            return;
        }
        if (!S_ISREG(st.st_mode)) {
            out_.skipped.push_back(child + ": " + kindOf(st.st_mode));
            return;
        }
        const size_t size = size_t(st.st_size);
        if (size > limits_.max_file_bytes) {
            out_.skipped.push_back(child + ": " + formatBytes(size) + ", over the limit of " +
                                   formatBytes(limits_.max_file_bytes) + " a file");
            return;
        }
        if (bytes_ + size > limits_.max_total_bytes) {
            out_.stopped = "more than " + formatBytes(limits_.max_total_bytes) + " in all";
            return;
        }
        const std::string to_path = dst_path + "/" + name;
        const Fd out(::openat(dst, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
        if (out.fd < 0) throw osError("cannot create", to_path);
        // At most the size fstat gave (and one byte more, to see a file that grows): never past the cap.
        std::string buf(size + 1, '\0');
        size_t got = 0;
        while (got < buf.size()) {
            const ssize_t n = ::read(in.fd, buf.data() + got, buf.size() - got);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;
            got += size_t(n);
        }
        if (got > size) {
            out_.skipped.push_back(child + ": grew while it was copied");
            ::unlinkat(dst, name.c_str(), 0);
            return;
        }
        for (size_t put = 0; put < got;) {
            const ssize_t n = ::write(out.fd, buf.data() + put, got - put);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) throw osError("cannot write", to_path);
            put += size_t(n);
        }
        bytes_ += got;
        out_.files.push_back(child);
    }

    const TreeCopyLimits& limits_;
    CopiedTree& out_;
    size_t entries_ = 0, bytes_ = 0;
};

}  // namespace

std::string CopiedTree::whySkipped(const std::string& relative) const {
    for (const std::string& s : skipped)
        if (s.size() > relative.size() + 2 && s.compare(0, relative.size(), relative) == 0 &&
            s.compare(relative.size(), 2, ": ") == 0)
            return s.substr(relative.size() + 2);
    return {};
}

CopiedTree copyRegularTree(const std::string& from, const std::string& to, const TreeCopyLimits& limits) {
    const Fd src(::open(from.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (src.fd < 0) throw osError("cannot open the folder", from);
    if (::mkdir(to.c_str(), 0700) != 0) throw osError("cannot make the folder", to);
    const Fd dst(::open(to.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (dst.fd < 0) throw osError("cannot open the folder", to);
    CopiedTree out;
    TreeCopier(limits, out).folder(src.fd, dst.fd, "", to, 0);
    return out;
}

}  // namespace sp
