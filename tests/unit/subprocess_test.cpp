// core/subprocess: the one way the program starts, waits for and kills its children (the model
// import sandbox, the grader's renders, ffmpeg).
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/subprocess.h"

namespace sp {
namespace {

using Clock = std::chrono::steady_clock;

SpawnRequest shell(const std::string& script, std::vector<ChildFd> fds = {}) {
    return {"/bin/sh", {"sh", "-c", script}, std::move(fds), false};
}

TEST(Subprocess, ExitCodesAndSignalsAreReported) {
    std::optional<Subprocess> ok = Subprocess::spawn(shell("exit 0"));
    ASSERT_TRUE(ok);
    EXPECT_TRUE(ok->wait().success());
    std::optional<Subprocess> three = Subprocess::spawn(shell("exit 3"));
    ASSERT_TRUE(three);
    const ExitStatus s = three->wait();
    EXPECT_EQ(s.code, 3);
    EXPECT_EQ(s.signal, 0);
    std::optional<Subprocess> killed = Subprocess::spawn(shell("kill -TERM $$"));
    ASSERT_TRUE(killed);
    const ExitStatus k = killed->wait();
    EXPECT_FALSE(k.exited());
    EXPECT_EQ(k.signal, SIGTERM);
}

TEST(Subprocess, ADeadlineEndsTheWaitAndAKillEndsTheChild) {
    std::optional<Subprocess> sleeper = Subprocess::spawn(shell("sleep 30"));
    ASSERT_TRUE(sleeper);
    const auto start = Clock::now();
    EXPECT_FALSE(sleeper->waitUntil(start + std::chrono::milliseconds(200)));
    const double waited = std::chrono::duration<double>(Clock::now() - start).count();
    EXPECT_GE(waited, 0.19);
    sleeper->kill(SIGKILL);
    const std::optional<ExitStatus> s = sleeper->waitUntil(Clock::now() + std::chrono::seconds(20));
    ASSERT_TRUE(s);
    EXPECT_EQ(s->signal, SIGKILL);
    // A child that ends before its deadline is seen at once, not at the deadline.
    std::optional<Subprocess> quick = Subprocess::spawn(shell("exit 5"));
    ASSERT_TRUE(quick);
    const std::optional<ExitStatus> q = quick->waitUntil(Clock::now() + std::chrono::seconds(60));
    ASSERT_TRUE(q);
    EXPECT_EQ(q->code, 5);
}

TEST(Subprocess, TheDescriptorMapIsWhatTheChildGets) {
    const std::string dir = std::string(SP_TEST_OUTPUT_DIR) + "/subprocess";
    std::filesystem::create_directories(dir);
    int fds[2];
    ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);
    std::optional<Subprocess> child = Subprocess::spawn(
        shell("echo to-three >&3; echo to-out; echo to-err >&2; cat",
              {ChildFd::dup(fds[1], 3), ChildFd::read("/dev/null", 0), ChildFd::write(dir + "/out.txt", 1),
               ChildFd::write(dir + "/err.txt", 2)}));
    ::close(fds[1]);
    ASSERT_TRUE(child);
    char buf[64] = {};
    const ssize_t n = ::read(fds[0], buf, sizeof buf - 1);
    ::close(fds[0]);
    EXPECT_EQ(std::string(buf, n > 0 ? size_t(n) : 0), "to-three\n");
    EXPECT_TRUE(child->wait().success());  // cat read /dev/null: ends at once
    auto text = [](const std::string& p) {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    EXPECT_EQ(text(dir + "/out.txt"), "to-out\n");
    EXPECT_EQ(text(dir + "/err.txt"), "to-err\n");
}

TEST(Subprocess, AProgramThatCannotStartSaysWhyAndNoChildOutlivesItsOwner) {
    std::string why;
    EXPECT_FALSE(Subprocess::spawn({"/nonexistent/program", {"program"}, {}, false}, &why));
    EXPECT_NE(why.find("No such file"), std::string::npos) << why;
    pid_t pid = -1;
    {
        std::optional<Subprocess> sleeper = Subprocess::spawn(shell("sleep 30"));
        ASSERT_TRUE(sleeper);
        pid = sleeper->pid();
        EXPECT_EQ(::kill(pid, 0), 0);
    }
    // Killed and reaped: no process, not even a zombie, has the number.
    EXPECT_EQ(::kill(pid, 0), -1);
    EXPECT_EQ(errno, ESRCH);
}

}  // namespace
}  // namespace sp
