// The file watcher on its own: each way of saving is one settled change,
// unchanged bytes are none, swap files are ignored, a burst is one change.
#include <filesystem>
#include <fstream>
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
