// A small JSON reader for the program's own reports (--merge-reports):
// an explicit stack instead of recursion, at most 64 levels deep, on text
// that the caller has already read with a size cap. Numbers are doubles.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sp::json {

struct Value {
    enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
    bool boolean = false;
    double number = 0.0;
    std::string string;
    std::vector<Value> array;
    std::vector<std::pair<std::string, Value>> object;  // in file order

    const Value* get(std::string_view key) const;  // null when absent or not an object
    bool isObject() const { return type == Type::Object; }
    bool isArray() const { return type == Type::Array; }
};

struct ParseError : std::runtime_error {
    ParseError(size_t offset, const std::string& what);
    size_t offset;  // byte offset of the problem
};

// Throws ParseError ("at byte N: expected ...").
Value parse(std::string_view text);

// The value written back as compact JSON (numbers as json::number writes them).
std::string write(const Value& v);

}  // namespace sp::json
