// Child processes: started with posix_spawn (which shares the parent's memory until the exec instead
// of copying its page tables: docs/performance.md), given exactly the descriptors a descriptor map
// names, waited for with a deadline, killed, and never left as zombies. One implementation for the
// model import sandbox (io/model_import_sandbox.cpp), the grader's child renders and the video pipe
// to ffmpeg, so that EINTR, deadlines and clean-up are handled in one place.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace sp {

// What one descriptor of the child is: a descriptor of the parent duplicated onto it, or a file opened.
struct ChildFd {
    enum class Kind { Dup, Read, Write } kind = Kind::Dup;
    int child = -1;        // the number in the child (0, 1, 2, 3, ...)
    int parent = -1;       // Dup: the parent's descriptor (close-on-exec is cleared on the child's copy)
    std::string path;      // Read / Write: the file to open (Write creates or truncates it, mode 0600)

    static ChildFd dup(int parent_fd, int child_fd) { return {Kind::Dup, child_fd, parent_fd, {}}; }
    static ChildFd read(const std::string& path, int child_fd) { return {Kind::Read, child_fd, -1, path}; }
    static ChildFd write(const std::string& path, int child_fd) { return {Kind::Write, child_fd, -1, path}; }
};

struct SpawnRequest {
    std::string program;             // the executable's path (no PATH search)
    std::vector<std::string> argv;   // argv[0] first
    std::vector<ChildFd> fds;        // every other descriptor is closed on exec (the parent opens with O_CLOEXEC)
    bool default_signals = false;    // start with no signal blocked and SIGPIPE at its default action
};

struct ExitStatus {
    int code = -1;    // the exit code, when it exited
    int signal = 0;   // the signal that ended it, when one did
    bool exited() const { return code >= 0; }
    bool success() const { return code == 0; }
};

class Subprocess {
public:
    // Starts the child; nullopt and `error` (errno's text) when posix_spawn fails.
    static std::optional<Subprocess> spawn(const SpawnRequest& request, std::string* error = nullptr);
    // Takes charge of a child started otherwise (fork), to wait for and kill it the same way.
    static Subprocess adopt(pid_t pid);

    Subprocess(Subprocess&& other) noexcept;
    Subprocess& operator=(Subprocess&& other) noexcept;
    Subprocess(const Subprocess&) = delete;
    Subprocess& operator=(const Subprocess&) = delete;
    // A child still running is killed (SIGKILL) and reaped.
    ~Subprocess();

    pid_t pid() const { return pid_; }
    // Waits for the child to end, or until `deadline`; its status, or nullopt when the deadline came first.
    std::optional<ExitStatus> waitUntil(std::chrono::steady_clock::time_point deadline);
    ExitStatus wait();  // as long as it takes
    void kill(int signal);  // nothing when it has been reaped already
    // The status once waited for.
    const std::optional<ExitStatus>& status() const { return status_; }

private:
    explicit Subprocess(pid_t pid) : pid_(pid) {}
    bool reap(int flags);  // waitpid, EINTR retried; true when the child's status was taken

    pid_t pid_ = -1;
    std::optional<ExitStatus> status_;
};

}  // namespace sp
