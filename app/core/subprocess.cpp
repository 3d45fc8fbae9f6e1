#include "core/subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

extern char** environ;

namespace sp {

namespace {

// A descriptor that becomes readable when the child ends (Linux 5.3 on), or -1: then waitUntil polls.
int pidFd(pid_t pid) {
#ifdef SYS_pidfd_open
    const long fd = ::syscall(SYS_pidfd_open, pid, 0);
    if (fd >= 0) {
        ::fcntl(int(fd), F_SETFD, FD_CLOEXEC);
        return int(fd);
    }
#endif
    (void)pid;
    return -1;
}

}  // namespace

std::optional<Subprocess> Subprocess::spawn(const SpawnRequest& request, std::string* error) {
    std::vector<char*> argv;
    std::vector<std::string> args = request.argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawnattr_t attr;
    int rc = posix_spawn_file_actions_init(&actions);
    if (rc == 0 && (rc = posix_spawnattr_init(&attr)) != 0) posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        if (error) *error = std::strerror(rc);
        return std::nullopt;
    }
    for (const ChildFd& f : request.fds) {
        switch (f.kind) {
            // dup2 onto the same number clears close-on-exec (POSIX.1-2017, glibc 2.29 on).
            case ChildFd::Kind::Dup: posix_spawn_file_actions_adddup2(&actions, f.parent, f.child); break;
            case ChildFd::Kind::Read: posix_spawn_file_actions_addopen(&actions, f.child, f.path.c_str(), O_RDONLY, 0); break;
            case ChildFd::Kind::Write:
                posix_spawn_file_actions_addopen(&actions, f.child, f.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
                break;
        }
    }
    if (request.default_signals) {
        // A caller's thread may block signals; the child starts with none blocked and SIGPIPE default.
        sigset_t none, defaults;
        sigemptyset(&none);
        sigemptyset(&defaults);
        sigaddset(&defaults, SIGPIPE);
        posix_spawnattr_setsigmask(&attr, &none);
        posix_spawnattr_setsigdefault(&attr, &defaults);
        posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    }
    pid_t pid = -1;
    rc = ::posix_spawn(&pid, request.program.c_str(), &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) {
        if (error) *error = std::strerror(rc);
        return std::nullopt;
    }
    return Subprocess(pid);
}

Subprocess Subprocess::adopt(pid_t pid) { return Subprocess(pid); }

Subprocess::Subprocess(Subprocess&& other) noexcept : pid_(other.pid_), status_(other.status_) { other.pid_ = -1; }

Subprocess& Subprocess::operator=(Subprocess&& other) noexcept {
    if (this != &other) {
        if (pid_ > 0 && !status_) {
            kill(SIGKILL);
            wait();
        }
        pid_ = other.pid_;
        status_ = other.status_;
        other.pid_ = -1;
    }
    return *this;
}

Subprocess::~Subprocess() {
    if (pid_ > 0 && !status_) {
        kill(SIGKILL);
        wait();
    }
}

bool Subprocess::reap(int flags) {
    if (status_ || pid_ <= 0) return bool(status_);
    int raw = 0;
    pid_t got;
    while ((got = ::waitpid(pid_, &raw, flags)) < 0 && errno == EINTR) {
    }
    if (got != pid_) {
        if (got < 0) status_ = ExitStatus{};  // not our child any more (ECHILD): nothing left to wait for
        return bool(status_);
    }
    ExitStatus s;
    if (WIFEXITED(raw)) s.code = WEXITSTATUS(raw);
    if (WIFSIGNALED(raw)) s.signal = WTERMSIG(raw);
    status_ = s;
    return true;
}

std::optional<ExitStatus> Subprocess::waitUntil(std::chrono::steady_clock::time_point deadline) {
    if (reap(WNOHANG)) return status_;
    const int fd = pidFd(pid_);
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) break;
        if (fd >= 0) {
            pollfd p{fd, POLLIN, 0};
            const int r = ::poll(&p, 1, int(std::min<long long>(left.count(), 1000)));
            if (r < 0 && errno != EINTR) break;
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(std::min<long long>(left.count(), 10)));
        }
        if (reap(WNOHANG)) break;
    }
    if (fd >= 0) ::close(fd);
    if (!status_) reap(WNOHANG);
    return status_;
}

ExitStatus Subprocess::wait() {
    reap(0);
    return status_.value_or(ExitStatus{});
}

void Subprocess::kill(int signal) {
    if (pid_ > 0 && !status_) ::kill(pid_, signal);
}

}  // namespace sp
