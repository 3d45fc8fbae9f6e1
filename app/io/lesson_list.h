// The lessons: an ordered path through the course's presets, read from a
// plain list (presets/lessons.txt): one preset file a line, relative to the
// list's folder; "## Chapter name" starts a chapter; "#" comments and blank
// lines are skipped. Not a .toml file, so `--all presets` does not take it
// for a preset. At most 64 KiB and 1,000 lessons.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sp {

struct Lesson {
    std::string chapter;
    std::string preset;  // absolute path
};

// Throws std::runtime_error with the file and line when it cannot be read or a line is too long.
std::vector<Lesson> readLessonList(const std::string& path);

// The lesson after (step +1) or before (-1) the preset `current` (an absolute path); the first (or last)
// when `current` is not in the list; nullopt for an empty list.
std::optional<size_t> nextLesson(const std::vector<Lesson>& lessons, const std::string& current, int step);

}  // namespace sp
