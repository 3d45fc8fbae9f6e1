// The file watcher on its own: each way of saving is one settled change,
// unchanged bytes are none, swap files are ignored, a burst is one change.
#include <filesystem>
#include <fstream>
#include <atomic>
#include <optional>
#include <thread>

#include <gtest/gtest.h>

#include "io/file_watcher.h"

namespace sp {
namespace {

namespace fs = std::filesystem;
using Clock = FileWatcher::Clock;

struct Fixture {
    std::string dir, file;
    FileWatcher watcher;
    explicit Fixture(const std::string& name) {
        dir = std::string(SP_TEST_OUTPUT_DIR) + "/watcher/" + name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        file = dir + "/shader.frag";
        std::ofstream(file) << "version 1\n";
        watcher.setFiles({file});
    }
    // Waits up to a second for settled changes.
    std::vector<FileWatcher::Change> changes(double wait_s = 0.3) {
        std::vector<FileWatcher::Change> all;
        auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait_s));
        while (Clock::now() < end) {
            auto c = watcher.takeSettled(Clock::now());
            all.insert(all.end(), c.begin(), c.end());
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return all;
    }
};

TEST(FileWatcher, EachSaveStyleIsOneChange) {
    Fixture f("styles");
    auto run = [&](const char* what, auto&& save) {
        save();
        auto c = f.changes();
        ASSERT_EQ(c.size(), 1u) << what;
        EXPECT_EQ(c[0].path, f.file) << what;
        EXPECT_TRUE(c[0].exists) << what;
    };
    int n = 1;
    run("truncate + write", [&] { std::ofstream(f.file) << "version " << ++n << "\n"; });
    run("rename over", [&] {
        std::ofstream(f.file + ".tmp") << "version " << ++n << "\n";
        fs::rename(f.file + ".tmp", f.file);
    });
    run("sed -i", [&] { std::system(("sed -i 's/version/VERSION/' '" + f.file + "'").c_str()); });
    run("delete + recreate", [&] {
        fs::remove(f.file);
        std::ofstream(f.file) << "version " << ++n << "\n";
    });
    run("cp over", [&] {
        std::ofstream(f.dir + "/other") << "copied " << ++n << "\n";
        std::system(("cp '" + f.dir + "/other' '" + f.file + "'").c_str());
    });
    run("vim-style backup and write", [&] {
        std::ofstream(f.dir + "/4913") << "";
        fs::remove(f.dir + "/4913");
        fs::rename(f.file, f.file + "~");
        std::ofstream(f.file) << "vim " << ++n << "\n";
        fs::remove(f.file + "~");
    });
}

TEST(FileWatcher, UnchangedBytesAreNoChange) {
    Fixture f("same");
    std::ofstream(f.file) << "version 1\n";  // the same content again
    EXPECT_TRUE(f.changes().empty());
}

TEST(FileWatcher, OtherFilesAndSwapFilesAreIgnored) {
    Fixture f("ignored");
    std::ofstream(f.dir + "/.shader.frag.swp") << "swap";
    std::ofstream(f.dir + "/shader.frag~") << "backup";
    std::ofstream(f.dir + "/unrelated.txt") << "x";
    EXPECT_TRUE(f.changes().empty());
    EXPECT_TRUE(FileWatcher::ignoredName("4913"));
    EXPECT_TRUE(FileWatcher::ignoredName(".#shader.frag"));
    EXPECT_TRUE(FileWatcher::ignoredName(".preset.toml.tmp-AbC123"));
    EXPECT_FALSE(FileWatcher::ignoredName("shader.frag"));
}

TEST(FileWatcher, DeletionIsAChangeToGone) {
    Fixture f("deleted");
    fs::remove(f.file);
    auto c = f.changes();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_FALSE(c[0].exists);
}

TEST(FileWatcher, ABurstIsOneChangeOfTheFinalContent) {
    Fixture f("burst");
    for (int i = 0; i < 100; ++i) {
        std::ofstream(f.file + ".tmp") << "save " << i << "\n";
        fs::rename(f.file + ".tmp", f.file);
    }
    auto c = f.changes();
    EXPECT_EQ(c.size(), 1u);
}

TEST(FileWatcher, TheFirstSaveAfterACalmSkipsTheQuietPeriod) {
    Fixture f("calm");
    const auto forever = std::chrono::seconds(100);  // a quiet period that never ends within the test
    auto takeWithin = [&](double seconds) {
        auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
        while (Clock::now() < end) {
            auto c = f.watcher.takeSettled(Clock::now(), forever);
            if (!c.empty()) return c;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return std::vector<FileWatcher::Change>{};
    };
    std::ofstream(f.file + ".tmp") << "saved once\n";
    fs::rename(f.file + ".tmp", f.file);
    EXPECT_EQ(takeWithin(0.5).size(), 1u) << "a lone rename is a finished save: no quiet period needed";
    // A second save right after it is part of a burst: it waits for the quiet period.
    std::ofstream(f.file + ".tmp") << "saved twice\n";
    fs::rename(f.file + ".tmp", f.file);
    EXPECT_TRUE(takeWithin(0.2).empty());
    EXPECT_EQ(f.changes().size(), 1u);  // and is taken once it is quiet
    // A modify still open is never a finished save, calm or not.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::ofstream out(f.file);
    out << "half" << std::flush;
    EXPECT_TRUE(takeWithin(0.2).empty());
}

TEST(FileWatcher, AWriteStillOpenIsNotTaken) {
    Fixture f("open");
    {
        std::ofstream out(f.file);
        out << "half" << std::flush;  // modified, not closed
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        EXPECT_TRUE(f.watcher.takeSettled(Clock::now()).empty());
        out << " and the rest\n";
    }
    auto c = f.changes();
    ASSERT_EQ(c.size(), 1u);
}

TEST(FileWatcher, DetectionIsTimestampedByTheReaderThread) {
    Fixture f("latency");
    auto before = Clock::now();
    std::ofstream(f.file) << "new\n";
    auto c = f.changes();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_GE(c[0].first_event, before);
    EXPECT_LT(c[0].first_event - before, std::chrono::milliseconds(50));
}

}  // namespace
}  // namespace sp

// Issue #9: the watch survives its folders.
namespace sp {
namespace {

// The last change seen for `file` within `wait_s`, if any.
std::optional<FileWatcher::Change> lastChangeOf(Fixture& f, const std::string& file, double wait_s = 1.0) {
    std::optional<FileWatcher::Change> last;
    for (auto& c : f.changes(wait_s))
        if (c.path == file) last = c;
    return last;
}

TEST(FileWatcherFolders, FolderDeletedThenRecreatedIsWatchedAgain) {
    Fixture f("folder_deleted");
    fs::remove_all(f.dir);
    auto gone = lastChangeOf(f, f.file);
    ASSERT_TRUE(gone);
    EXPECT_FALSE(gone->exists);
    fs::create_directories(f.dir);
    std::ofstream(f.file) << "version 2\n";
    auto back = lastChangeOf(f, f.file);
    ASSERT_TRUE(back) << "the recreated folder's file was not seen";
    EXPECT_TRUE(back->exists);
    // Later saves in the new folder are seen within a second.
    std::ofstream(f.file) << "version 3\n";
    auto later = lastChangeOf(f, f.file);
    ASSERT_TRUE(later) << "a save after the folder came back was not seen";
}

TEST(FileWatcherFolders, FolderRenamedAwayAndBackIsWatchedAgain) {
    Fixture f("folder_renamed");
    const std::string away = f.dir + ".away";
    fs::remove_all(away);
    fs::rename(f.dir, away);
    auto gone = lastChangeOf(f, f.file);
    ASSERT_TRUE(gone);
    EXPECT_FALSE(gone->exists);
    // Edits in the folder while it is elsewhere are not the watched file's.
    std::ofstream(away + "/shader.frag") << "version 2\n";
    fs::rename(away, f.dir);
    auto back = lastChangeOf(f, f.file);
    ASSERT_TRUE(back);
    EXPECT_TRUE(back->exists);
    std::ofstream(f.file) << "version 3\n";
    ASSERT_TRUE(lastChangeOf(f, f.file)) << "a save after the rename back was not seen";
}

TEST(FileWatcherFolders, FolderReplacedAsByGitCheckoutIsWatchedAgain) {
    Fixture f("folder_checkout");
    // git checkout of a branch where the folder differs: the folder is removed whole and written anew.
    const std::string fresh = f.dir + ".new";
    fs::remove_all(fresh);
    fs::create_directories(fresh);
    std::ofstream(fresh + "/shader.frag") << "other branch\n";
    fs::remove_all(f.dir);
    fs::rename(fresh, f.dir);
    auto c = lastChangeOf(f, f.file);
    ASSERT_TRUE(c);
    EXPECT_TRUE(c->exists);
    std::ofstream(f.file) << "edited on the other branch\n";
    ASSERT_TRUE(lastChangeOf(f, f.file));
}

TEST(FileWatcherFolders, FolderMissingAtFirstIsWatchedWhenItAppears) {
    const std::string dir = std::string(SP_TEST_OUTPUT_DIR) + "/watcher/late_folder";
    fs::remove_all(dir);
    FileWatcher w;
    w.setFiles({dir + "/a.glsl"});
    fs::create_directories(dir);
    std::ofstream(dir + "/a.glsl") << "x\n";
    bool seen = false;
    for (int i = 0; i < 100 && !seen; ++i) {
        for (auto& c : w.takeSettled(Clock::now())) seen |= c.path == dir + "/a.glsl" && c.exists;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(seen);
}

TEST(FileWatcherFolders, QueueOverflowRescansEveryFile) {
    Fixture f("overflow");
    const std::string other = f.dir + "/other.glsl";
    std::ofstream(other) << "1\n";
    f.watcher.setFiles({f.file, other});
    // Stall the reader thread inside its wake-up call while far more events than the kernel's queue
    // holds (fs.inotify.max_queued_events, 16384 by default) arrive; the last change is then lost
    // from the queue and only a rescan can find it.
    std::atomic<bool> stall{true};
    f.watcher.setWakeup([&] {
        while (stall) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    });
    std::ofstream(f.file) << "start\n";  // wakes the reader, which then stalls
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    int max_events = 16384;
    std::ifstream("/proc/sys/fs/inotify/max_queued_events") >> max_events;
    for (int i = 0; i < max_events + 100; ++i) std::ofstream(f.dir + "/noise.tmp") << i;
    std::ofstream(other) << "2\n";
    stall = false;
    auto c = lastChangeOf(f, other);
    ASSERT_TRUE(c) << "the change behind the overflow was lost";
    EXPECT_TRUE(c->exists);
}

}  // namespace
}  // namespace sp
