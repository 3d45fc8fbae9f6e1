// Watching the files a scene is made of, for live reload.
//
// inotify watches the *directories* holding the files, so every way an editor
// saves is seen: writing in place, truncate + write, a temporary file renamed
// over the original (vim, VS Code, JetBrains, `sed -i`), delete + recreate,
// `git checkout`, `cp` over it. A reader thread timestamps each event as it
// arrives (detection is not delayed to the next frame) and queues it; the
// front end takes the *settled* changes once per frame:
// - settled = the last event was a completed write, a rename or a delete,
//   and no event came for `quiet` since: a burst of saves is one change, and
//   a file still being written (a modify without its close) is never read;
// - except the first save after a calm: a completed write or a rename onto
//   the file, when the file's last change was taken more than `calm` ago, is
//   taken at once, without the quiet period (it is what every single save of
//   an editor looks like; a burst still coalesces after its first save);
// - unchanged bytes (by content hash) are not a change;
// - editors' swap and backup files (`*.swp`, `*~`, `4913`, `.#*`) and our
//   own temporary files (`.NAME.tmp-XXXXXX`) are ignored;
// - the watch survives its folders: a watched folder that is deleted or
//   renamed away (its files then count as deleted) is looked for again every
//   100 ms and rewatched when a folder of that name is back (recreated,
//   renamed back, `git checkout` of another branch), and an inotify queue
//   overflow (IN_Q_OVERFLOW) rescans every file: in both cases the files are
//   hashed again and those that differ are reported as changes.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace sp {

class FileWatcher {
public:
    using Clock = std::chrono::steady_clock;

    struct Change {
        std::string path;
        bool exists = true;              // false: deleted (or renamed away)
        Clock::time_point first_event;   // when the reader thread saw the first event of the burst
        Clock::time_point last_event;
    };

    // Throws std::runtime_error when inotify is not available.
    FileWatcher();
    ~FileWatcher();
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;

    // The files to report on (absolute, normalized paths); their directories
    // are watched. Files new to the set have their current content hashed.
    void setFiles(const std::set<std::string>& files);

    // Changes that have settled by `now`.
    std::vector<Change> takeSettled(Clock::time_point now, Clock::duration quiet = std::chrono::milliseconds(5),
                                    Clock::duration calm = std::chrono::milliseconds(50));

    // Whether events wait to settle (a caller that sleeps must come back soon).
    bool hasPending();

    // Called on the reader thread after each event on a watched file (e.g. to wake a waiting loop).
    void setWakeup(std::function<void()> wakeup);

    static bool ignoredName(const std::string& filename);
    static uint64_t contentHash(const std::string& path, bool& exists);

private:
    struct Pending {
        Clock::time_point first, last;
        bool complete = false;    // the last event finished a write, rename or delete
        bool written = false;     // ... and it was a finished write or a rename onto the file
    };
    void run();
    // With mutex_ held: watch `dir` if it exists now (else it is missing); whether it is watched.
    bool watchDir(const std::string& dir);
    // With mutex_ held: every watched file in `dir` ("" = all) is to be hashed again.
    void rescan(const std::string& dir, Clock::time_point now);
    // With mutex_ held: retry the missing folders; whether any came back.
    bool retryMissing(Clock::time_point now);

    int fd_ = -1;
    int stop_fd_ = -1;
    int retry_fd_ = -1;  // wakes the reader to start retrying missing folders
    std::thread reader_;
    std::mutex mutex_;
    std::map<int, std::string> dir_of_wd_;
    std::map<std::string, int> wd_of_dir_;
    std::set<std::string> missing_dirs_;  // folders of watched files that are not there (yet)
    std::set<std::string> files_;
    std::map<std::string, uint64_t> hashes_;
    std::map<std::string, bool> existed_;
    std::map<std::string, Pending> pending_;
    std::map<std::string, Clock::time_point> taken_;  // when each file's last change was taken
    std::function<void()> wakeup_;
};

}  // namespace sp
