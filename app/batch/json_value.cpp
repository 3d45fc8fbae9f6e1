#include "batch/json_value.h"

#include "batch/json_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sp::json {

namespace {
constexpr size_t kMaxDepth = 64;

std::string numberText(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

class Parser {
public:
    explicit Parser(std::string_view t) : t_(t) {}

    Value run() {
        Value root;
        // The stack holds the containers being filled; `pending_key` the key of an object's next value.
        struct Frame {
            Value* v;
            std::string pending_key;
        };
        std::vector<Frame> stack;
        auto place = [&](Value&& v) -> Value* {
            if (stack.empty()) {
                root = std::move(v);
                return &root;
            }
            Frame& f = stack.back();
            if (f.v->type == Value::Type::Array) {
                f.v->array.push_back(std::move(v));
                return &f.v->array.back();
            }
            f.v->object.emplace_back(std::move(f.pending_key), std::move(v));
            return &f.v->object.back().second;
        };
        bool done = false;
        while (!done) {
            skip();
            // Where a value is expected: in an object, first a key and a colon.
            if (!stack.empty() && stack.back().v->type == Value::Type::Object) {
                skip();
                if (peek() != '"') fail("expected a string key");
                stack.back().pending_key = readString();
                skip();
                if (peek() != ':') fail("expected ':'");
                ++i_;
                skip();
            }
            const char c = peek();
            bool opened = false;
            if (c == '{' || c == '[') {
                if (stack.size() >= kMaxDepth) fail("nested more than 64 deep");
                ++i_;
                Value v;
                v.type = c == '{' ? Value::Type::Object : Value::Type::Array;
                Value* at = place(std::move(v));
                skip();
                const char close = c == '{' ? '}' : ']';
                if (peek() == close) {
                    ++i_;
                } else {
                    stack.push_back({at, {}});
                    opened = true;
                }
            } else {
                place(scalar());
            }
            if (opened) continue;
            // After a value: a comma (next element) or the closing brackets.
            for (;;) {
                skip();
                if (stack.empty()) {
                    done = true;
                    break;
                }
                const char close = stack.back().v->type == Value::Type::Object ? '}' : ']';
                if (peek() == ',') {
                    ++i_;
                    break;
                }
                if (peek() != close) fail(std::string("expected ',' or '") + close + "'");
                ++i_;
                stack.pop_back();
            }
        }
        skip();
        if (i_ != t_.size()) fail("text after the value");
        return root;
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw ParseError(i_, what); }
    char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
    void skip() {
        while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\r' || t_[i_] == '\t')) ++i_;
    }
    bool word(std::string_view w) {
        if (t_.substr(i_, w.size()) != w) return false;
        i_ += w.size();
        return true;
    }
    Value scalar() {
        Value v;
        const char c = peek();
        if (c == '"') {
            v.type = Value::Type::String;
            v.string = readString();
        } else if (word("true")) {
            v.type = Value::Type::Bool;
            v.boolean = true;
        } else if (word("false")) {
            v.type = Value::Type::Bool;
        } else if (word("null")) {
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            const size_t start = i_;
            while (i_ < t_.size() && std::string_view("+-.eE0123456789").find(t_[i_]) != std::string_view::npos) ++i_;
            if (i_ - start > 64) fail("a number too long");
            std::string text(t_.substr(start, i_ - start));
            char* end = nullptr;
            v.type = Value::Type::Number;
            v.number = std::strtod(text.c_str(), &end);
            if (end != text.c_str() + text.size()) fail("a malformed number");
        } else {
            fail("expected a value");
        }
        return v;
    }
    std::string readString() {
        ++i_;  // the opening quote
        std::string out;
        for (;;) {
            if (i_ >= t_.size()) fail("an unterminated string");
            const char c = t_[i_++];
            if (c == '"') return out;
            if (c != '\\') {
                out += c;
                continue;
            }
            if (i_ >= t_.size()) fail("an unterminated string");
            const char e = t_[i_++];
            switch (e) {
                case 'n': out += '\n'; break;
                case 't': out += '\t'; break;
                case 'r': out += '\r'; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'u': {
                    if (i_ + 4 > t_.size()) fail("a short \\u escape");
                    unsigned code = 0;
                    for (int k = 0; k < 4; ++k) {
                        const char h = t_[i_++];
                        code <<= 4;
                        if (h >= '0' && h <= '9') code |= unsigned(h - '0');
                        else if (h >= 'a' && h <= 'f') code |= unsigned(h - 'a' + 10);
                        else if (h >= 'A' && h <= 'F') code |= unsigned(h - 'A' + 10);
                        else fail("a malformed \\u escape");
                    }
                    // UTF-8 of the code unit (surrogate pairs are kept as two units: reports are ASCII).
                    if (code < 0x80) {
                        out += char(code);
                    } else if (code < 0x800) {
                        out += char(0xC0 | (code >> 6));
                        out += char(0x80 | (code & 0x3F));
                    } else {
                        out += char(0xE0 | (code >> 12));
                        out += char(0x80 | ((code >> 6) & 0x3F));
                        out += char(0x80 | (code & 0x3F));
                    }
                    break;
                }
                default: out += e;  // \" \\ \/
            }
        }
    }

    std::string_view t_;
    size_t i_ = 0;
};
}  // namespace

ParseError::ParseError(size_t at, const std::string& what)
    : std::runtime_error("at byte " + std::to_string(at) + ": " + what), offset(at) {}

const Value* Value::get(std::string_view key) const {
    if (type != Type::Object) return nullptr;
    for (const auto& [k, v] : object)
        if (k == key) return &v;
    return nullptr;
}

Value parse(std::string_view text) { return Parser(text).run(); }

std::string write(const Value& root) {
    // Iterative too: a work list of values still to write and closing brackets.
    std::string out;
    struct Item {
        const Value* v;
        const std::string* key;  // when the value is an object member
        char close;              // a closing bracket instead of a value
        bool comma;
    };
    std::vector<Item> todo{{&root, nullptr, 0, false}};
    while (!todo.empty()) {
        Item it = todo.back();
        todo.pop_back();
        if (it.close) {
            out += it.close;
            continue;
        }
        if (it.comma) out += ',';
        if (it.key) out += quoted(*it.key) + ":";
        const Value& v = *it.v;
        switch (v.type) {
            case Value::Type::Null: out += "null"; break;
            case Value::Type::Bool: out += v.boolean ? "true" : "false"; break;
            case Value::Type::Number: out += numberText(v.number); break;
            case Value::Type::String: out += quoted(v.string); break;
            case Value::Type::Array:
                out += '[';
                todo.push_back({nullptr, nullptr, ']', false});
                for (size_t i = v.array.size(); i-- > 0;) todo.push_back({&v.array[i], nullptr, 0, i > 0});
                break;
            case Value::Type::Object:
                out += '{';
                todo.push_back({nullptr, nullptr, '}', false});
                for (size_t i = v.object.size(); i-- > 0;)
                    todo.push_back({&v.object[i].second, &v.object[i].first, 0, i > 0});
                break;
        }
    }
    return out;
}

}  // namespace sp::json
