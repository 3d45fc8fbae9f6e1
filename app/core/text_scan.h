// A left-to-right scanner for one line of user text (GLSL directives, `// ui:`
// annotations, compiler logs). Every step moves forward or fails, so a line
// costs time linear in its length and constant stack: the replacement for
// std::regex, whose backtracking matcher recursed once per character and
// overflowed the stack on a 40,000-character line.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace sp {

class LineScanner {
public:
    explicit LineScanner(std::string_view line) : s_(line) {}

    bool atEnd() const { return i_ >= s_.size(); }
    char peek() const { return atEnd() ? '\0' : s_[i_]; }
    std::string_view rest() const { return s_.substr(i_); }

    // Spaces and tabs (and the other ASCII blanks a regex's \s matches).
    void skipSpace() {
        while (!atEnd() && isSpace(s_[i_])) ++i_;
    }
    bool eat(char c) {
        if (peek() != c) return false;
        ++i_;
        return true;
    }
    // `word` as a whole identifier: "include" matches in "include \"a\"", not in "includes".
    bool eatWord(std::string_view word) {
        if (s_.substr(i_, word.size()) != word) return false;
        const size_t end = i_ + word.size();
        if (end < s_.size() && isIdentChar(s_[end])) return false;
        i_ = end;
        return true;
    }
    // [A-Za-z0-9_]+ (a GLSL identifier or type name); empty if none.
    std::string_view identifier() {
        const size_t start = i_;
        while (!atEnd() && isIdentChar(s_[i_])) ++i_;
        return s_.substr(start, i_ - start);
    }
    // A run of non-blank characters (a word of an annotation); empty at the end.
    std::string_view token() {
        const size_t start = i_;
        while (!atEnd() && !isSpace(s_[i_])) ++i_;
        return s_.substr(start, i_ - start);
    }
    // A decimal number of at most 9 digits (longer ones are refused: no overflow).
    std::optional<int> number() {
        const size_t start = i_;
        int64_t v = 0;
        while (!atEnd() && s_[i_] >= '0' && s_[i_] <= '9') {
            if (i_ - start >= 9) return std::nullopt;
            v = v * 10 + (s_[i_] - '0');
            ++i_;
        }
        if (i_ == start) return std::nullopt;
        return int(v);
    }
    // Everything up to (not including) `c`, consuming through `c`; nullopt if no `c`.
    std::optional<std::string_view> until(char c) {
        const size_t end = s_.find(c, i_);
        if (end == std::string_view::npos) return std::nullopt;
        std::string_view out = s_.substr(i_, end - i_);
        i_ = end + 1;
        return out;
    }

    static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\n'; }
    static bool isIdentChar(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    }

private:
    std::string_view s_;
    size_t i_ = 0;
};

}  // namespace sp
