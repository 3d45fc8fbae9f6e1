#include "io/file_watcher.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <poll.h>
#include <stdexcept>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>

#include "core/hash.h"

namespace sp {

namespace fs = std::filesystem;

namespace {
constexpr uint32_t kMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_MODIFY;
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
    std::ifstream in(path, std::ios::binary);
    exists = bool(in);
    Fnv1a h;
    char buf[65536];
    while (in) {
        in.read(buf, sizeof buf);
        h.bytes(buf, size_t(in.gcount()));
    }
    return h.h;
}

FileWatcher::FileWatcher() {
    fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error(std::string("inotify is not available: ") + std::strerror(errno));
    stop_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    reader_ = std::thread([this] { run(); });
}

FileWatcher::~FileWatcher() {
    uint64_t one = 1;
    if (write(stop_fd_, &one, sizeof one) < 0) {
    }
    if (reader_.joinable()) reader_.join();
    close(stop_fd_);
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
    for (const std::string& d : dirs) {
        if (wd_of_dir_.count(d)) continue;
        int wd = inotify_add_watch(fd_, d.c_str(), kMask);
        if (wd < 0) continue;  // a folder that does not exist (yet): nothing to watch
        wd_of_dir_[d] = wd;
        dir_of_wd_[wd] = d;
    }
    for (const std::string& f : files) {
        if (files_.count(f)) continue;
        bool exists = false;
        hashes_[f] = contentHash(f, exists);
        existed_[f] = exists;
    }
    files_ = files;
}

void FileWatcher::run() {
    alignas(inotify_event) char buf[16384];
    pollfd fds[2] = {{fd_, POLLIN, 0}, {stop_fd_, POLLIN, 0}};
    for (;;) {
        if (poll(fds, 2, -1) < 0) {
            if (errno == EINTR) continue;
            return;
        }
        if (fds[1].revents) return;
        ssize_t n = read(fd_, buf, sizeof buf);
        if (n <= 0) continue;
        const auto now = Clock::now();
        std::function<void()> wake;
        bool relevant = false;  // an event on a watched file: others (an editor's temporary file) wake nobody
        {
            std::lock_guard<std::mutex> lock(mutex_);
            for (char* p = buf; p < buf + n;) {
                auto* e = reinterpret_cast<inotify_event*>(p);
                p += sizeof(inotify_event) + e->len;
                auto dir = dir_of_wd_.find(e->wd);
                if (dir == dir_of_wd_.end() || e->len == 0) continue;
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
