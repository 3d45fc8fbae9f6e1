#include "io/lesson_list.h"

#include <filesystem>
#include <stdexcept>

#include "core/bounded_read.h"

namespace sp {

namespace fs = std::filesystem;

std::vector<Lesson> readLessonList(const std::string& path) {
    const std::string text = readRegularFile(path, 64 * 1024);
    const fs::path dir = fs::absolute(fs::path(path)).parent_path();
    std::vector<Lesson> out;
    std::string chapter;
    size_t line_no = 0;
    for (size_t at = 0; at < text.size();) {
        size_t end = text.find('\n', at);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(at, end - at);
        at = end + 1;
        ++line_no;
        if (line.size() > 512) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": line too long");
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
        size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos) continue;
        line = line.substr(first);
        if (line.rfind("##", 0) == 0) {
            chapter = line.substr(line.find_first_not_of("# \t") == std::string::npos ? line.size() : line.find_first_not_of("# \t"));
            continue;
        }
        if (line[0] == '#') continue;
        if (out.size() >= 1000) throw std::runtime_error(path + ": more than 1000 lessons");
        out.push_back({chapter, (dir / line).lexically_normal().string()});
    }
    return out;
}

std::optional<size_t> nextLesson(const std::vector<Lesson>& lessons, const std::string& current, int step) {
    if (lessons.empty()) return std::nullopt;
    for (size_t i = 0; i < lessons.size(); ++i)
        if (lessons[i].preset == current) {
            const long n = long(lessons.size());
            return size_t(((long(i) + step) % n + n) % n);
        }
    return step >= 0 ? 0 : lessons.size() - 1;
}

}  // namespace sp
