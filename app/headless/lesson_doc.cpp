#include "headless/lesson_doc.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "io/lesson_list.h"
#include "scene/preset.h"

namespace sp {

namespace {

// A table cell: one line, its pipes escaped.
std::string cell(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\n' || c == '\r') out += ' ';
        else if (c == '|') out += "\\|";
        else out += c;
    }
    return out;
}

}  // namespace

std::string lessonsMarkdown(const std::string& lessons_txt) {
    const std::vector<Lesson> lessons = readLessonList(lessons_txt);
    std::ostringstream md;
    md << "# Lessons\n\n"
          "<!-- Generated from presets/lessons.txt by `playground --print-lessons > docs/lessons.md`; "
          "the test Lessons.TheDocIsGeneratedFromTheList checks it. -->\n\n"
          "`presets/lessons.txt` is a path through the course: one preset a line, chapter by chapter in the\n"
          "order the course's notes run (`## Chapter`). In the window `PgDn` opens the next lesson and `PgUp`\n"
          "the previous one (from a preset that is not a lesson, the first or the last); the Info panel shows\n"
          "\"Lesson N of M: chapter\", the preset's title, its explanation with the formula, and its `look_at`\n"
          "line (where in the picture to look). Where a compare preset shows two settings side by side, it\n"
          "stands for the two single presets, which stay in `presets/` for figures and tests. It is a plain\n"
          "list, not a `.toml`, so that `--all presets` does not take it for a preset.\n\n"
       << lessons.size() << " lessons:\n";
    std::string chapter;
    int chapter_number = 0;
    for (size_t i = 0; i < lessons.size(); ++i) {
        const Lesson& l = lessons[i];
        if (l.chapter != chapter || i == 0) {
            chapter = l.chapter;
            md << "\n## " << ++chapter_number << ". " << chapter << "\n\n| step | preset | title | look at |\n| --- | --- | --- | --- |\n";
        }
        Scene scene;
        try {
            scene = loadPresetFile(l.preset);
        } catch (const std::exception& e) {
            throw std::runtime_error(lessons_txt + ": lesson " + std::to_string(i + 1) + ": " + e.what());
        }
        md << "| " << i + 1 << " | `" << std::filesystem::path(l.preset).stem().string() << "` | " << cell(scene.title)
           << " | " << cell(scene.look_at) << " |\n";
    }
    return md.str();
}

}  // namespace sp
