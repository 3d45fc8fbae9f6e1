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
#include <functional>
#include <utility>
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

// The same strict parse, but each element of the top-level object's array `key` is handed to `each`
// as it closes, with its byte span [begin, end) in `text` (an object's or array's; empty for a
// scalar, whose start the lexer has passed), and not kept: the root comes back with
// that array empty. A report of millions of entries is read in the memory of one. An exception from
// `each` ends the parse and reaches the caller.
using ElementHandler = std::function<void(Json&& element, size_t begin, size_t end)>;
Json parseStreamingArray(std::string_view text, const std::string& key, const ElementHandler& each);

// The line and column (from 1, in bytes) of byte `offset` of `text`.
std::pair<size_t, size_t> lineColumn(std::string_view text, size_t offset);

// What write() gives for `v` when it stands at `column` of a line whose container is indented by
// `indent` (a value written in parts: the reports' entries); and whether it goes on one line there.
std::string writeAt(const Json& v, size_t indent, size_t column);
bool fitsOnOneLine(const Json& v, size_t column);

}  // namespace sp::json
