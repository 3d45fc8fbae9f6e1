// JSON for every reader and writer of the program (--probe, --mesh-info, the reports, --merge-reports,
// the grader's results, the batch's resume state), through nlohmann-json (Debian's nlohmann-json3-dev):
// `ordered_json`, so keys stay in the order they were written.
//
// Writing never produces what a strict reader rejects: strings are escaped by the library, and bytes
// that are not UTF-8 (a Latin-1 file name) are written as U+FFFD; numbers are finite (null otherwise).
// Reading is strict: invalid JSON, a key given twice in one object, or nesting deeper than
// kMaxDepth is a ParseError with the line and column (the library alone keeps the last of two
// duplicates silently, and gives byte offsets).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace sp::json {

using Json = nlohmann::ordered_json;

// A value computed in single precision (the formulas, the shaders' numbers) as the presets write it:
// the shortest decimal that reads back as the same float ("0.1", not 0.10000000149011612), an
// integral value as an integer; null when not finite.
Json number(double v);
// A value rounded as printf's `format` rounds it ("%.6g", "%.4f"): timings and percentages.
Json rounded(double v, const char* format);
Json vec2(const glm::vec2& v);
Json vec3(const glm::vec3& v);
Json vec4(const glm::vec4& v);

// The text of a value: objects and arrays on one line while they fit in kWidth columns
// ({"a": 1, "b": [1, 2]}), else one member a line, indented by two spaces. Ends without a newline.
inline constexpr size_t kWidth = 120;
std::string write(const Json& v);
// A string as a JSON string literal ("a\"b"): write(Json(s)).
std::string quoted(const std::string& s);

inline constexpr size_t kMaxDepth = 64;

struct ParseError : std::runtime_error {
    ParseError(size_t line, size_t column, const std::string& reason);
    size_t line, column;  // from 1, in bytes
    std::string reason;   // without the place
};

// Throws ParseError("line L, column C: ..."). The caller has read `text` with a size cap.
Json parse(std::string_view text);

}  // namespace sp::json
