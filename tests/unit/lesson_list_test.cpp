// presets/lessons.txt: the lessons' order, read as a plain list; PgDn / PgUp walk it.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/lesson_list.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

TEST(Lessons, ShippedListNamesExistingPresetsInChapters) {
    const std::vector<Lesson> lessons = readLessonList(std::string(SP_SOURCE_DIR) + "/presets/lessons.txt");
    ASSERT_GE(lessons.size(), 40u);
    for (const Lesson& l : lessons) {
        EXPECT_TRUE(fs::is_regular_file(l.preset)) << l.preset;
        EXPECT_FALSE(l.chapter.empty()) << l.preset;
    }
    EXPECT_EQ(lessons.front().chapter, "Overview");
}

TEST(Lessons, NextAndPreviousWrapAndStartAtTheEnds) {
    const fs::path dir = fs::path(SP_TEST_OUTPUT_DIR) / "lessons";
    fs::create_directories(dir);
    std::ofstream(dir / "l.txt") << "# comment\n\n## One\na.toml\n  b.toml  \r\n## Two\nsub/c.toml\n";
    const std::vector<Lesson> l = readLessonList((dir / "l.txt").string());
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l[0].chapter, "One");
    EXPECT_EQ(l[2].chapter, "Two");
    EXPECT_EQ(l[1].preset, (fs::absolute(dir) / "b.toml").lexically_normal().string());
    EXPECT_EQ(nextLesson(l, l[0].preset, 1), 1u);
    EXPECT_EQ(nextLesson(l, l[2].preset, 1), 0u);
    EXPECT_EQ(nextLesson(l, l[0].preset, -1), 2u);
    EXPECT_EQ(nextLesson(l, "/elsewhere.toml", 1), 0u);
    EXPECT_EQ(nextLesson(l, "/elsewhere.toml", -1), 2u);
    EXPECT_FALSE(nextLesson({}, "/x.toml", 1));
    std::ofstream(dir / "long.txt") << std::string(600, 'x') << "\n";
    EXPECT_THROW(readLessonList((dir / "long.txt").string()), std::runtime_error);
}

}  // namespace
}  // namespace sp
