// No function under app/ is over 80 lines, outside declarative tables (the preset schema's
// declarations): a long function is split into named steps. A function that must wait to be split
// goes into kNotYetSplit with the issue that will split it; the list can only shrink: the test fails
// on a new long function, and on a listed one that is short now (take it off the list).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "source_file.h"

namespace {

namespace fs = std::filesystem;

constexpr int kLimit = 80;

struct Function {
    std::string name;  // the last identifier before its parameter list: "Renderer::prepare" -> "prepare"
    int first_line = 0, lines = 0;
};

// The name of the function whose signature is `head` (the text since the last ';', '{' or '}').
std::string functionName(const std::string& head) {
    const size_t paren = head.find('(');
    if (paren == std::string::npos) return "";
    size_t end = paren;
    while (end > 0 && head[end - 1] == ' ') --end;
    size_t begin = end;
    while (begin > 0 && (std::isalnum(static_cast<unsigned char>(head[begin - 1])) || head[begin - 1] == '_' ||
                         head[begin - 1] == ':' || head[begin - 1] == '~'))
        --begin;
    return head.substr(begin, end - begin);
}

// Every function body of `text` at namespace or class level, with its length from its signature's
// first line to its closing brace. Comments, strings and characters are skipped; a brace that opens a
// namespace, class, struct, enum or an initializer is not a function's.
std::vector<Function> functions(const std::string& text) {
    enum class Kind { Namespace, Class, Function, Block };
    struct Open {
        Kind kind;
        Function f;
    };
    std::vector<Open> stack;
    std::vector<Function> out;
    std::string head;  // the text since the last ; { or } at this level, spaces collapsed
    int line = 1, head_line = 1;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            if (!head.empty() && head.back() != ' ') head += ' ';
            continue;
        }
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            while (i < text.size() && text[i] != '\n') ++i;
            --i;
            continue;
        }
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
            for (i += 2; i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/'); ++i)
                if (text[i] == '\n') ++line;
            ++i;
            continue;
        }
        if (c == '"' || c == '\'') {
            // A raw string R"(...)" runs to its closing )".
            if (c == '"' && i > 0 && text[i - 1] == 'R') {
                const size_t open = text.find('(', i);
                const std::string close = ")" + text.substr(i + 1, open - i - 1) + "\"";
                const size_t end = text.find(close, open);
                for (size_t k = i; k < end && k < text.size(); ++k) line += text[k] == '\n';
                i = end + close.size() - 1;
                head += "\"\"";
                continue;
            }
            for (++i; i < text.size() && text[i] != c; ++i)
                if (text[i] == '\\') ++i;
            head += "\"\"";
            continue;
        }
        if (c == '#' && (head.empty() || head == " ")) {  // a preprocessor line
            while (i < text.size() && text[i] != '\n') ++i;
            --i;
            continue;
        }
        if (head.empty() || head == " ") head_line = line;
        if (c == '{') {
            const bool outside = std::all_of(stack.begin(), stack.end(), [](const Open& o) {
                return o.kind == Kind::Namespace || o.kind == Kind::Class;
            });
            Open o{Kind::Block, {}};
            const bool type = head.find("class ") != std::string::npos || head.find("struct ") != std::string::npos ||
                              head.find("enum ") != std::string::npos || head.find("union ") != std::string::npos;
            if (head.find("namespace") != std::string::npos || head.find("extern \"\"") != std::string::npos)
                o.kind = Kind::Namespace;
            else if (outside && head.find(')') != std::string::npos && head.find('=') == std::string::npos)
                o.kind = Kind::Function;
            else if (outside && type && head.find('(') == std::string::npos)
                o.kind = Kind::Class;
            if (o.kind == Kind::Function) o.f = {functionName(head), head_line, 0};
            stack.push_back(o);
            head.clear();
            continue;
        }
        if (c == '}') {
            if (!stack.empty()) {
                Open o = stack.back();
                stack.pop_back();
                if (o.kind == Kind::Function) {
                    o.f.lines = line - o.f.first_line + 1;
                    out.push_back(o.f);
                }
            }
            head.clear();
            continue;
        }
        if (c == ';') {
            head.clear();
            continue;
        }
        if (c == ' ' || c == '\t') {
            if (!head.empty() && head.back() != ' ') head += ' ';
            continue;
        }
        head += c;
    }
    return out;
}

using sp::test::readSourceFile;

// Declarative tables: one row a key or uniform, where the length is the number of rows.
const std::set<std::string> kDeclarativeTables = {
    "app/scene/schema.cpp:declareSceneTables", "app/scene/schema.cpp:declareObjectTables",
};

// Still to be split into named steps (none since issue #22 split the last eighteen). Take one off when it is.
const std::set<std::string> kNotYetSplit = {};

TEST(FunctionLength, TheCounterFindsFunctionsAndTheirLines) {
    const std::string text =
        "namespace sp {\nnamespace {\nint f(int a) {\n    if (a) {\n        return 1;\n    }\n    return 0;\n}\n}\n"
        "struct S {\n    int g() const { return 2; }\n    int x = 3;\n};\n"
        "void S2::h(const std::string& s,\n           int n) {\n    const char* t = \"{ not a brace\";\n"
        "    auto l = [&] { return '}'; };\n    // } in a comment\n}\n}  // namespace sp\n";
    const std::vector<Function> fs = functions(text);
    ASSERT_EQ(fs.size(), 3u);
    EXPECT_EQ(fs[0].name, "f");
    EXPECT_EQ(fs[0].first_line, 3);
    EXPECT_EQ(fs[0].lines, 6);
    EXPECT_EQ(fs[1].name, "g");
    EXPECT_EQ(fs[1].lines, 1);
    EXPECT_EQ(fs[2].name, "S2::h");
    EXPECT_EQ(fs[2].first_line, 14);
    EXPECT_EQ(fs[2].lines, 6);
}

TEST(FunctionLength, NoFunctionIsOver80LinesOutsideTheTables) {
    std::vector<std::string> too_long, split_now;
    std::set<std::string> seen;
    size_t count = 0;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SP_SOURCE_DIR) / "app")) {
        const std::string ext = e.path().extension().string();
        if (!e.is_regular_file() || (ext != ".cpp" && ext != ".h")) continue;
        const std::string file = fs::relative(e.path(), fs::path(SP_SOURCE_DIR)).string();
        for (const Function& f : functions(readSourceFile(e.path()))) {
            ++count;
            const std::string key = file + ":" + f.name;
            seen.insert(key);
            const bool listed = kDeclarativeTables.count(key) || kNotYetSplit.count(key);
            if (f.lines > kLimit && !listed)
                too_long.push_back(key + " (line " + std::to_string(f.first_line) + "): " + std::to_string(f.lines) + " lines");
            if (f.lines <= kLimit && kNotYetSplit.count(key))
                split_now.push_back(key + ": " + std::to_string(f.lines) + " lines now; take it off kNotYetSplit");
        }
    }
    EXPECT_GT(count, 500u);
    std::string a, b;
    for (const std::string& s : too_long) a += s + "\n";
    for (const std::string& s : split_now) b += s + "\n";
    EXPECT_TRUE(too_long.empty()) << "functions over " << kLimit << " lines: split each into named steps\n" << a;
    EXPECT_TRUE(split_now.empty()) << b;
    for (const std::string& k : kNotYetSplit) EXPECT_TRUE(seen.count(k)) << k << " is gone: take it off kNotYetSplit";
}

}  // namespace
