#include "core/atomic_file.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace sp {

namespace fs = std::filesystem;

namespace {
WriteFailed osError(const std::string& what, const std::string& path) {
    return WriteFailed(what + " " + path + ": " + std::strerror(errno));
}

std::string kindOf(const struct stat& st) {
    if (S_ISDIR(st.st_mode)) return "a folder";
    if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
    if (S_ISSOCK(st.st_mode)) return "a socket";
    return "not a regular file";
}

// SP_FAULT_KILL_DURING_SAVE, or -1.
long long faultPoint() {
    const char* v = std::getenv("SP_FAULT_KILL_DURING_SAVE");
    if (!v || !*v) return -1;
    return std::strtoll(v, nullptr, 10);
}

void killHere() {
    ::raise(SIGKILL);
    ::_exit(137);  // not reached
}
}  // namespace

mode_t processUmask() {
    // /proc/self/status says it without changing it (Linux 4.7 and later): the umask(2) dance of
    // setting and restoring it races with any other thread creating a file meanwhile.
    if (FILE* f = std::fopen("/proc/self/status", "re")) {
        char line[256];
        while (std::fgets(line, sizeof line, f))
            if (std::strncmp(line, "Umask:", 6) == 0) {
                std::fclose(f);
                return mode_t(std::strtoul(line + 6, nullptr, 8)) & 0777;
            }
        std::fclose(f);
    }
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
}

mode_t modeForReplacement(const std::string& target) {
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 07777;
    return 0666 & ~processUmask();
}

bool isTemporaryName(const std::string& n) {
    // ".NAME.tmp-XXXXXX": mkstemp fills the six X.
    const size_t at = n.rfind(".tmp-");
    return n.size() > 1 && n[0] == '.' && at != std::string::npos && at > 0 && n.size() - at == 11;
}

std::string checkWritableTarget(const std::string& path) {
    if (path.empty()) throw WriteRefused("no output file named");
    struct stat st {};
    std::string target = path;
    if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
        char buf[PATH_MAX];
        if (!::realpath(path.c_str(), buf))
            throw WriteRefused(path + ": is a symlink to a missing file; refusing to write through it");
        target = buf;
    }
    if (::stat(target.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode))
            throw WriteRefused(path + ": is " + kindOf(st) + "; only regular files are written");
        return target;
    }
    if (errno != ENOENT) throw WriteRefused(path + ": " + std::strerror(errno));
    const fs::path parent = fs::path(target).parent_path();
    const std::string dir = parent.empty() ? std::string(".") : parent.string();
    if (::stat(dir.c_str(), &st) != 0) throw WriteRefused(path + ": the folder " + dir + " does not exist");
    if (!S_ISDIR(st.st_mode)) throw WriteRefused(path + ": " + dir + " is not a folder");
    return target;
}

AtomicFileWriter::AtomicFileWriter(const std::string& path) : path_(path), target_(checkWritableTarget(path)) {
    const fs::path t(target_);
    const fs::path dir = t.parent_path().empty() ? fs::path(".") : t.parent_path();
    // A leading '.' and a '.tmp-' infix so that file watchers can ignore it.
    temporary_ = (dir / ("." + t.filename().string() + ".tmp-XXXXXX")).string();
    fd_ = ::mkstemp(temporary_.data());
    if (fd_ < 0) throw osError("cannot create a temporary file for", path);
    fault_ = faultPoint();
}

AtomicFileWriter::~AtomicFileWriter() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(temporary_.c_str());
}

void AtomicFileWriter::write(std::string_view bytes) {
    const char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        size_t chunk = left;
        if (fault_ >= 0 && size_t(fault_) >= written_) {
            if (size_t(fault_) == written_) killHere();
            chunk = std::min(chunk, size_t(fault_) - written_);
        }
        const ssize_t n = ::write(fd_, p, chunk);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw osError("cannot write", temporary_);
        }
        p += n;
        left -= static_cast<size_t>(n);
        written_ += static_cast<size_t>(n);
    }
}

void AtomicFileWriter::commit() {
    // The fault points past the bytes: after the flush (K = size + 1) or after the rename (K = size + 2).
    if (fault_ >= 0 && size_t(fault_) == written_) killHere();
    // mkstemp creates 0600: the file gets the mode it had (grades.csv kept 0600 stays 0600), or for a
    // new file what open(2) would give it, 0666 less the process's umask.
    ::fchmod(fd_, modeForReplacement(target_));
    const int fd = fd_;
    fd_ = -1;
    if (::fsync(fd) != 0 || ::close(fd) != 0) throw osError("cannot flush", temporary_);
    if (fault_ >= 0 && size_t(fault_) == written_ + 1) killHere();
    if (std::rename(temporary_.c_str(), target_.c_str()) != 0) throw osError("cannot rename the temporary file over", path_);
    committed_ = true;
    if (fault_ >= 0 && size_t(fault_) == written_ + 2) killHere();
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
    AtomicFileWriter out(path);
    out.write(bytes);
    out.commit();
}

int removeStaleTemporaries(const std::string& folder, std::chrono::seconds age) {
    std::error_code ec;
    int removed = 0;
    const auto now = fs::file_time_type::clock::now();
    fs::directory_iterator it(folder.empty() ? "." : folder, ec), end;
    // A folder of a million files is not ours to sweep: look at a bounded number of entries.
    for (int seen = 0; !ec && it != end && seen < 100000; it.increment(ec), ++seen) {
        const std::string name = it->path().filename().string();
        if (!isTemporaryName(name) || !it->is_regular_file(ec)) continue;
        const auto written = fs::last_write_time(it->path(), ec);
        if (ec || now - written < age) continue;
        if (fs::remove(it->path(), ec)) ++removed;
    }
    return removed;
}

}  // namespace sp
