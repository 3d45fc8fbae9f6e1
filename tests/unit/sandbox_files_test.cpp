// The files of the grader's sandbox (issue #23): names made from any bytes (core/file_names), the copy
// of a submission that follows no link (core/tree_copy), the private folder, and the modes of files
// written atomically (core/atomic_file).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/file_names.h"
#include "core/private_folder.h"
#include "core/tree_copy.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

TEST(FileNames, AnyNameMapsOneToOneAndNeverToTheProgramsOwn) {
    EXPECT_EQ(portableFileName("alice"), "alice");
    EXPECT_EQ(portableFileName("a_b"), "a_b");
    EXPECT_EQ(portableFileName("a b"), "a%20b");
    EXPECT_EQ(portableFileName("Zo\xc3\xab"), "Zo%C3%AB");
    EXPECT_EQ(portableFileName("grades.csv"), "grades%2Ecsv");
    EXPECT_EQ(portableFileName("_reference"), "%5Freference");
    EXPECT_EQ(portableFileName(""), "_");
    EXPECT_EQ(portableFileName(".."), "%2E%2E");
    EXPECT_EQ(portableFileName("50%"), "50%25");
    // Every name of up to two bytes from a small alphabet: distinct names, distinct files, decoded back.
    const std::string alphabet = std::string("a_ .%/\"\\\t\xe9\xc3") + '\0';
    std::vector<std::string> names = {""};
    for (char c : alphabet) {
        names.push_back(std::string(1, c));
        for (char d : alphabet) names.push_back(std::string(1, c) + d);
    }
    std::set<std::string> files;
    for (const std::string& n : names) {
        const std::string f = portableFileName(n);
        EXPECT_TRUE(files.insert(f).second) << f;
        EXPECT_EQ(f.find_first_of("./"), std::string::npos) << f;
        if (!n.empty()) {
            EXPECT_NE(f[0], '_') << f << ": only the empty name starts with _";
        }
        ASSERT_TRUE(decodeFileName(f).has_value()) << f;
        EXPECT_EQ(*decodeFileName(f), n);
    }
    // What portableFileName never writes does not decode.
    for (const char* bad : {"a.b", "%2", "%zz", "%61", "_x", "%2e"}) EXPECT_FALSE(decodeFileName(bad).has_value()) << bad;
}

class TreeCopyTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::path(SP_TEST_OUTPUT_DIR) / "tree_copy";
        fs::remove_all(root_);
        fs::create_directories(root_ / "from/sub/deeper");
        write("from/a.frag", "void main() {}\n");
        write("from/sub/b.glsl", "// b\n");
        write("from/sub/deeper/c.txt", "c");
        write("from/.hidden", "x");
        fs::create_directories(root_ / "from/__MACOSX");
        write("from/__MACOSX/a.frag", "junk");
        write(std::string("outside"), "SECRET");
        fs::create_symlink(root_ / "outside", root_ / "from/link.frag");
        fs::create_directory_symlink(root_, root_ / "from/up");
        ASSERT_EQ(::mkfifo((root_ / "from/pipe.frag").c_str(), 0644), 0);
    }
    void write(const std::string& rel, const std::string& text) { std::ofstream(root_ / rel) << text; }
    fs::path root_;
};

TEST_F(TreeCopyTest, RegularFilesAreCopiedAndLinksFifosAndHiddenFilesAreNot) {
    const CopiedTree c = copyRegularTree((root_ / "from").string(), (root_ / "to").string());
    EXPECT_EQ(c.files, (std::vector<std::string>{"a.frag", "sub/b.glsl", "sub/deeper/c.txt"}));
    EXPECT_TRUE(c.stopped.empty()) << c.stopped;
    EXPECT_NE(c.whySkipped("link.frag").find("symbolic link"), std::string::npos) << c.whySkipped("link.frag");
    EXPECT_NE(c.whySkipped("up").find("symbolic link"), std::string::npos);
    EXPECT_NE(c.whySkipped("pipe.frag").find("FIFO"), std::string::npos);
    EXPECT_EQ(c.whySkipped("a.frag"), "");
    EXPECT_FALSE(fs::exists(root_ / "to/.hidden"));
    EXPECT_FALSE(fs::exists(root_ / "to/__MACOSX"));
    EXPECT_FALSE(fs::exists(fs::symlink_status(root_ / "to/link.frag")));
    std::ifstream in(root_ / "to/sub/deeper/c.txt");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "c");
    struct stat st {};
    ASSERT_EQ(::stat((root_ / "to").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u) << "the sandbox is private";
    // The destination must be new: nothing is copied into a folder that exists (or a link planted there).
    EXPECT_THROW(copyRegularTree((root_ / "from").string(), (root_ / "to").string()), std::runtime_error);
}

TEST_F(TreeCopyTest, EveryLimitIsKept) {
    TreeCopyLimits small;
    small.max_file_bytes = 10;
    small.max_depth = 1;
    CopiedTree c = copyRegularTree((root_ / "from").string(), (root_ / "small").string(), small);
    EXPECT_EQ(c.files, (std::vector<std::string>{"sub/b.glsl"}));
    EXPECT_NE(c.whySkipped("a.frag").find("over the limit of 10 bytes"), std::string::npos) << c.whySkipped("a.frag");
    EXPECT_NE(c.whySkipped("sub/deeper").find("deeper than 1"), std::string::npos);
    TreeCopyLimits few;
    few.max_entries = 2;
    c = copyRegularTree((root_ / "from").string(), (root_ / "few").string(), few);
    EXPECT_NE(c.stopped.find("more than 2 files and folders"), std::string::npos) << c.stopped;
    TreeCopyLimits total;
    total.max_total_bytes = 16;
    c = copyRegularTree((root_ / "from").string(), (root_ / "total").string(), total);
    EXPECT_NE(c.stopped.find("more than 16 bytes in all"), std::string::npos) << c.stopped;
}

TEST(PrivateFolder, IsMadeOursAndRemovedWithItsFiles) {
    std::string path;
    {
        PrivateFolder f("test");
        path = f.path();
        struct stat st {};
        ASSERT_EQ(::stat(path.c_str(), &st), 0);
        EXPECT_EQ(st.st_mode & 0777, 0700u);
        EXPECT_NE(path.find("shader-playground-test-"), std::string::npos);
        std::ofstream(path + "/state.json") << "{}";
    }
    EXPECT_FALSE(fs::exists(path));
}

TEST(AtomicFile, AReplacedFileKeepsItsModeAndANewOneGetsTheUmask) {
    const fs::path dir = fs::path(SP_TEST_OUTPUT_DIR) / "atomic_modes";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string kept = (dir / "grades.csv").string();
    writeFileAtomically(kept, "a\n");
    ASSERT_EQ(::chmod(kept.c_str(), 0600), 0);
    writeFileAtomically(kept, "b\n");
    struct stat st {};
    ASSERT_EQ(::stat(kept.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    const mode_t old = ::umask(027);
    writeFileAtomically((dir / "new.csv").string(), "c\n");
    ::umask(old);
    ASSERT_EQ(::stat((dir / "new.csv").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
}

}  // namespace
}  // namespace sp
