// docs/lessons.md, generated from presets/lessons.txt (`--print-lessons`): the lesson path chapter by
// chapter, each step with its preset, title and look_at line read from the preset itself, so the page
// cannot drift from the list or the presets (a test compares the two).
#pragma once

#include <string>

namespace sp {

// The Markdown page for the lesson list at `lessons_txt` (its presets relative to its folder). Throws
// std::runtime_error naming the file when the list or a preset cannot be read.
std::string lessonsMarkdown(const std::string& lessons_txt);

}  // namespace sp
