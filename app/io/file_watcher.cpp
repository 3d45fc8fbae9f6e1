#include "io/file_watcher.h"

#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <sys/stat.h>
#include <poll.h>
#include <stdexcept>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>

#include "core/bounded_read.h"
#include "core/hash.h"

namespace sp {

namespace fs = std::filesystem;

namespace {
constexpr uint32_t kMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_MODIFY |
                           IN_DELETE_SELF | IN_MOVE_SELF | IN_ONLYDIR;
// How often folders that are gone are looked for again.
constexpr int kMissingRetryMs = 100;
}  // namespace

bool FileWatcher::ignoredName(const std::string& n) {
    auto ends = [&](const char* s) {
        size_t k = std::strlen(s);
        return n.size() >= k && n.compare(n.size() - k, k, s) == 0;
    };
    return n == "4913" || ends(".swp") || ends(".swx") || ends(".swo") || ends("~") || n.rfind(".#", 0) == 0 ||
           (n.rfind(".", 0) == 0 && n.find(".tmp-") != std::string::npos);
}

uint64_t FileWatcher::contentHash(const std::string& path, bool& exists) {
    // A watched name may be replaced by a FIFO or a device: never block on one or read it
    // without end. Such a file hashes by its kind alone; the loaders then refuse it.
    Fnv1a h;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    exists = fd >= 0;
    if (fd < 0) return h.h;
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        h.bytes("special", 7);
        ::close(fd);
        return h.h;
    }
    char buf[65536];
    size_t total = 0;
    for (;;) {
        ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        h.bytes(buf, size_t(n));
        total += size_t(n);
        if (total > kMaxModelFileBytes) break;  // the largest file any loader accepts
    }
    ::close(fd);
    return h.h;
}

FileWatcher::FileWatcher() {
    fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error(std::string("inotify is not available: ") + std::strerror(errno));
    stop_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    retry_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    reader_ = std::thread([this] { run(); });
}

FileWatcher::~FileWatcher() {
    uint64_t one = 1;
    if (write(stop_fd_, &one, sizeof one) < 0) {
    }
    if (reader_.joinable()) reader_.join();
    close(stop_fd_);
    close(retry_fd_);
    close(fd_);
}

bool FileWatcher::hasPending() {
    std::lock_guard<std::mutex> lock(mutex_);
    return !pending_.empty();
}

void FileWatcher::setWakeup(std::function<void()> wakeup) {
    std::lock_guard<std::mutex> lock(mutex_);
    wakeup_ = std::move(wakeup);
}

void FileWatcher::setFiles(const std::set<std::string>& files) {
    std::set<std::string> dirs;
    for (const std::string& f : files) dirs.insert(fs::path(f).parent_path().string());
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = wd_of_dir_.begin(); it != wd_of_dir_.end();) {
        if (dirs.count(it->first)) {
            ++it;
            continue;
        }
        inotify_rm_watch(fd_, it->second);
        dir_of_wd_.erase(it->second);
        it = wd_of_dir_.erase(it);
    }
    for (auto it = missing_dirs_.begin(); it != missing_dirs_.end();)
        it = dirs.count(*it) ? std::next(it) : missing_dirs_.erase(it);
    bool had_missing = !missing_dirs_.empty();
    for (const std::string& d : dirs) {
        if (wd_of_dir_.count(d)) continue;
        watchDir(d);  // a folder that does not exist (yet) is looked for again
    }
    // The reader thread sleeps without a timeout while nothing is missing: wake it to start retrying.
    if (!had_missing && !missing_dirs_.empty()) {
        uint64_t one = 1;
        if (write(retry_fd_, &one, sizeof one) < 0) {
        }
    }
    for (const std::string& f : files) {
        if (files_.count(f)) continue;
        bool exists = false;
        hashes_[f] = contentHash(f, exists);
        existed_[f] = exists;
    }
    files_ = files;
}

bool FileWatcher::watchDir(const std::string& dir) {
    int wd = inotify_add_watch(fd_, dir.c_str(), kMask);
    if (wd < 0) {
        missing_dirs_.insert(dir);
        return false;
    }
    missing_dirs_.erase(dir);
    wd_of_dir_[dir] = wd;
    dir_of_wd_[wd] = dir;
    return true;
}

void FileWatcher::rescan(const std::string& dir, Clock::time_point now) {
    for (const std::string& f : files_) {
        if (!dir.empty() && fs::path(f).parent_path().string() != dir) continue;
        Pending& pend = pending_[f];
        if (pend.first == Clock::time_point{}) pend.first = now;
        pend.last = now;
        pend.complete = true;
        pend.written = true;
    }
}

bool FileWatcher::retryMissing(Clock::time_point now) {
    bool back = false;
    const std::set<std::string> missing = missing_dirs_;
    for (const std::string& d : missing) {
        if (!watchDir(d)) continue;
        rescan(d, now);  // whatever is in it now may differ from what was hashed
        back = true;
    }
    return back;
}

void FileWatcher::run() {
    alignas(inotify_event) char buf[16384];
    pollfd fds[3] = {{fd_, POLLIN, 0}, {stop_fd_, POLLIN, 0}, {retry_fd_, POLLIN, 0}};
    for (;;) {
        bool retrying;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            retrying = !missing_dirs_.empty();
        }
        const int ready = poll(fds, 3, retrying ? kMissingRetryMs : -1);
        if (ready < 0) {
            if (errno == EINTR) continue;
            return;
        }
        if (fds[1].revents) return;
        if (fds[2].revents) {
            uint64_t count;
            if (read(retry_fd_, &count, sizeof count) < 0) {
            }
        }
        ssize_t n = fds[0].revents ? read(fd_, buf, sizeof buf) : 0;
        const auto now = Clock::now();
        std::function<void()> wake;
        bool relevant = false;  // an event on a watched file: others (an editor's temporary file) wake nobody
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!missing_dirs_.empty() && retryMissing(now)) relevant = true;
            for (char* p = buf; n > 0 && p < buf + n;) {
                auto* e = reinterpret_cast<inotify_event*>(p);
                p += sizeof(inotify_event) + e->len;
                if (e->mask & IN_Q_OVERFLOW) {
                    // Events were lost: hash every file again.
                    rescan("", now);
                    relevant = true;
                    continue;
                }
                auto dir = dir_of_wd_.find(e->wd);
                if (dir == dir_of_wd_.end()) continue;
                if (e->mask & (IN_DELETE_SELF | IN_MOVE_SELF | IN_IGNORED)) {
                    // The folder is gone (or now elsewhere): its files count as deleted, and its
                    // name is looked for again until a folder is back there.
                    const std::string gone = dir->second;
                    if (!(e->mask & IN_IGNORED)) inotify_rm_watch(fd_, e->wd);
                    dir_of_wd_.erase(dir);
                    wd_of_dir_.erase(gone);
                    missing_dirs_.insert(gone);
                    rescan(gone, now);
                    relevant = true;
                    continue;
                }
                if (e->len == 0) continue;
                std::string name(e->name);
                if (ignoredName(name)) continue;
                std::string path = (fs::path(dir->second) / name).string();
                if (!files_.count(path)) continue;
                relevant = true;
                Pending& pend = pending_[path];
                if (pend.first == Clock::time_point{}) pend.first = now;
                pend.last = now;
                pend.complete = (e->mask & (IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_DELETE)) != 0;
                pend.written = (e->mask & (IN_CLOSE_WRITE | IN_MOVED_TO)) != 0;
            }
            wake = wakeup_;
        }
        if (wake && relevant) wake();
    }
}

std::vector<FileWatcher::Change> FileWatcher::takeSettled(Clock::time_point now, Clock::duration quiet,
                                                          Clock::duration calm) {
    std::vector<Change> out;
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = pending_.begin(); it != pending_.end();) {
        const Pending& p = it->second;
        // A write still open (modify without close) waits; after a second it is taken anyway.
        // The first finished save after a calm is taken at once: the quiet period is for bursts.
        auto taken = taken_.find(it->first);
        const bool first_after_calm = p.written && (taken == taken_.end() || p.first - taken->second > calm);
        const bool settled = first_after_calm ||
                             (now - p.last >= quiet && (p.complete || now - p.last >= std::chrono::seconds(1)));
        if (!settled) {
            ++it;
            continue;
        }
        bool exists = false;
        uint64_t h = contentHash(it->first, exists);
        bool changed = exists != existed_[it->first] || (exists && h != hashes_[it->first]);
        hashes_[it->first] = h;
        existed_[it->first] = exists;
        if (changed) out.push_back({it->first, exists, p.first, p.last});
        taken_[it->first] = now;
        it = pending_.erase(it);
    }
    return out;
}

}  // namespace sp
