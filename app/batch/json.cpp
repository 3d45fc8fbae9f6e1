#include "batch/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <optional>
#include <unordered_set>
#include <vector>

#include "scene/schema.h"

namespace sp::json {

namespace {

// A decimal text as a JSON number: integral values (within 2^53, where doubles are exact) as integers.
Json fromDecimal(const std::string& text) {
    const double v = std::strtod(text.c_str(), nullptr);
    if (!std::isfinite(v)) return nullptr;
    if (v == std::floor(v) && std::fabs(v) < 9007199254740992.0) return static_cast<std::int64_t>(v);
    return v;
}

std::string scalarText(const Json& v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); }

// Whether `v` written on one line takes at most `budget` characters; stops as soon as it does not.
// `budget` is what is left after the call.
bool fitsInline(const Json& v, long& budget) {
    if (!v.is_structured()) {
        budget -= long(scalarText(v).size());
        return budget >= 0;
    }
    budget -= 2;  // the brackets
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) budget -= 2;  // ", "
        first = false;
        if (v.is_object()) budget -= long(scalarText(Json(it.key())).size()) + 2;  // "key": 
        if (budget < 0 || !fitsInline(*it, budget)) return false;
    }
    return budget >= 0;
}

void writeInline(std::string& out, const Json& v) {
    if (!v.is_structured()) {
        out += scalarText(v);
        return;
    }
    out += v.is_object() ? '{' : '[';
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) out += ", ";
        first = false;
        if (v.is_object()) out += scalarText(Json(it.key())) + ": ";
        writeInline(out, *it);
    }
    out += v.is_object() ? '}' : ']';
}

// Our own values only (never a file's): their depth is the program's, a handful of levels.
void writeValue(std::string& out, const Json& v, size_t indent, size_t column) {
    long budget = long(kWidth) - long(column);
    if (!v.is_structured() || v.empty() || fitsInline(v, budget)) {
        writeInline(out, v);
        return;
    }
    out += v.is_object() ? "{\n" : "[\n";
    const std::string pad(indent + 2, ' ');
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) out += ",\n";
        first = false;
        out += pad;
        size_t col = pad.size();
        if (v.is_object()) {
            const std::string key = scalarText(Json(it.key())) + ": ";
            out += key;
            col += key.size();
        }
        writeValue(out, *it, indent + 2, col);
    }
    out += "\n" + std::string(indent, ' ') + (v.is_object() ? '}' : ']');
}

// The line and column (from 1, in bytes) of byte `offset` of `text`.
std::pair<size_t, size_t> lineColumnOf(std::string_view text, size_t offset) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

// What the library says, without its "[json.exception.parse_error.101] parse error at line 1, column 4: ".
std::string libraryReason(const std::string& what) {
    std::string s = what;
    if (s.rfind("[json.exception.", 0) == 0)
        if (const size_t end = s.find("] "); end != std::string::npos) s.erase(0, end + 2);
    if (s.rfind("parse error", 0) == 0)
        if (const size_t colon = s.find(": "); colon != std::string::npos) s.erase(0, colon + 2);
    return s;
}

// An input iterator over the text that remembers how far the library's lexer has read, so that a
// duplicate key (which the SAX interface reports without a position) can be placed.
struct CountingIterator {
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    const char* p = nullptr;
    const char* base = nullptr;
    size_t* read = nullptr;

    reference operator*() const {
        *read = size_t(p - base) + 1;
        return *p;
    }
    CountingIterator& operator++() {
        ++p;
        return *this;
    }
    CountingIterator operator++(int) {
        CountingIterator old = *this;
        ++p;
        return old;
    }
    bool operator==(const CountingIterator& o) const { return p == o.p; }
    bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

// The library's parser (no recursion: an explicit state stack) with a DOM built here: the open
// containers on a stack, each object's keys in a set to refuse a second one, the depth capped.
class StrictSax : public nlohmann::json_sax<Json> {
public:
    StrictSax(std::string_view text, const size_t* read) : text_(text), read_(read) {}
    // Hands the elements of root[key] to `each` instead of keeping them (parseStreamingArray).
    void streamArray(const std::string& key, const ElementHandler* each) {
        stream_key_ = key;
        each_ = each;
    }

    Json root;

    bool null() override { return put(nullptr); }
    bool boolean(bool v) override { return put(v); }
    bool number_integer(number_integer_t v) override { return put(v); }
    bool number_unsigned(number_unsigned_t v) override { return put(v); }
    bool number_float(number_float_t v, const string_t&) override { return put(v); }
    bool string(string_t& v) override { return put(std::move(v)); }
    bool binary(binary_t&) override { return fail(*read_, "binary values are not JSON"); }
    bool start_object(std::size_t) override { return open(Json::object()); }
    bool start_array(std::size_t) override { return open(Json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& k) override {
        if (!keys_.back().insert(k).second) return fail(*read_ - 1, "the key " + write(Json(k)) + " appears twice in one object");
        key_ = std::move(k);
        return true;
    }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
        return fail(position == 0 ? 0 : position - 1, libraryReason(e.what()));
    }

    void rethrow() const {
        if (error_) throw *error_;
    }

private:
    bool fail(size_t offset, const std::string& what) {
        const auto [line, column] = lineColumnOf(text_, offset);
        if (!error_) error_ = ParseError(line, column, what);
        return false;
    }

    // Puts `v` where the parser stands; returns where it went (the containers above it stay open,
    // so the pointers on the stack stay valid: nothing is added to a parent while its child is open).
    Json* place(Json v) {
        if (stack_.empty()) {
            root = std::move(v);
            return &root;
        }
        if (stack_.back() == streamed_) {  // an element of the streamed array: held alone until it closes
            element_ = std::move(v);
            element_begin_ = *read_ == 0 ? 0 : *read_ - 1;
            return &element_;
        }
        Json& top = *stack_.back();
        if (top.is_array()) {
            top.get_ref<Json::array_t&>().push_back(std::move(v));
            return &top.get_ref<Json::array_t&>().back();
        }
        // ordered_map is a vector of pairs: append without its linear search (the set did that).
        auto& members = top.get_ref<Json::object_t&>();
        members.Container::emplace_back(std::move(key_), std::move(v));
        return &members.back().second;
    }
    bool put(Json v) {
        place(std::move(v));
        if (streamed_ && stack_.back() == streamed_) {  // a scalar element: the lexer has read past its start
            element_begin_ = *read_;
            hand();
        }
        return true;
    }
    void hand() {
        (*each_)(std::move(element_), element_begin_, *read_);
        element_ = Json();
    }
    bool open(Json container) {
        if (stack_.size() >= kMaxDepth) return fail(*read_ - 1, "nests deeper than " + std::to_string(kMaxDepth) + " levels");
        const bool object = container.is_object();
        const bool streamed = each_ && stack_.size() == 1 && root.is_object() && !object && key_ == stream_key_;
        stack_.push_back(place(std::move(container)));
        if (streamed) streamed_ = stack_.back();
        if (object) keys_.emplace_back();
        return true;
    }
    bool close() {
        if (stack_.back()->is_object()) keys_.pop_back();
        if (stack_.back() == streamed_) streamed_ = nullptr;  // closed: its address may be reused
        stack_.pop_back();
        if (streamed_ && stack_.back() == streamed_) hand();
        return true;
    }

    std::string_view text_;
    const size_t* read_;
    std::vector<Json*> stack_;
    std::vector<std::unordered_set<std::string>> keys_;
    std::string key_;
    std::optional<ParseError> error_;
    std::string stream_key_;
    const ElementHandler* each_ = nullptr;
    Json* streamed_ = nullptr;  // the open array whose elements are handed on
    Json element_;
    size_t element_begin_ = 0;
};

}  // namespace

Json number(double v) { return std::isfinite(v) ? fromDecimal(schema::formatFloat(v)) : Json(nullptr); }

Json rounded(double v, const char* format) {
    if (!std::isfinite(v)) return nullptr;
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return fromDecimal(buf);
}

Json vec2(const glm::vec2& v) { return Json::array({number(v.x), number(v.y)}); }
Json vec3(const glm::vec3& v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }
Json vec4(const glm::vec4& v) { return Json::array({number(v.x), number(v.y), number(v.z), number(v.w)}); }

std::string write(const Json& v) {
    std::string out;
    writeValue(out, v, 0, 0);
    return out;
}

std::string quoted(const std::string& s) { return scalarText(Json(s)); }

ParseError::ParseError(size_t l, size_t c, const std::string& why)
    : std::runtime_error("line " + std::to_string(l) + ", column " + std::to_string(c) + ": " + why),
      line(l),
      column(c),
      reason(why) {}

std::pair<size_t, size_t> lineColumn(std::string_view text, size_t offset) { return lineColumnOf(text, offset); }

std::string writeAt(const Json& v, size_t indent, size_t column) {
    std::string out;
    writeValue(out, v, indent, column);
    return out;
}

bool fitsOnOneLine(const Json& v, size_t column) {
    long budget = long(kWidth) - long(column);
    return !v.is_structured() || v.empty() || fitsInline(v, budget);
}

namespace {
Json parseWith(std::string_view text, const std::string* key, const ElementHandler* each) {
    size_t read = 0;
    StrictSax sax(text, &read);
    if (key) sax.streamArray(*key, each);
    const CountingIterator first{text.data(), text.data(), &read}, last{text.data() + text.size(), text.data(), &read};
    const bool ok = Json::sax_parse(first, last, &sax, nlohmann::detail::input_format_t::json, true, false);
    sax.rethrow();
    if (!ok) throw ParseError(1, 1, "not JSON");
    return std::move(sax.root);
}
}  // namespace

Json parse(std::string_view text) { return parseWith(text, nullptr, nullptr); }

Json parseStreamingArray(std::string_view text, const std::string& key, const ElementHandler& each) {
    return parseWith(text, &key, &each);
}

}  // namespace sp::json
