#include "ui/formula_text.h"

#include "ui/ui_fonts.h"

#include <cctype>
#include <cfloat>

#include <imgui.h>

namespace sp {

namespace {

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

const char* greek(std::string_view w) {
    static const std::pair<const char*, const char*> letters[] = {
        {"alpha", "\u03b1"}, {"beta", "\u03b2"},   {"gamma", "\u03b3"},  {"delta", "\u03b4"}, {"epsilon", "\u03b5"},
        {"theta", "\u03b8"}, {"lambda", "\u03bb"}, {"mu", "\u03bc"},     {"pi", "\u03c0"},    {"rho", "\u03c1"},
        {"sigma", "\u03c3"}, {"phi", "\u03c6"},    {"omega", "\u03c9"},
    };
    for (const auto& [name, letter] : letters)
        if (w == name) return letter;
    return nullptr;
}

// Greek names within a word-only run (a superscript's contents).
std::string greekWords(std::string_view s) {
    std::string out;
    size_t i = 0;
    while (i < s.size()) {
        if (!isWordChar(s[i])) {
            out += s[i++];
            continue;
        }
        size_t j = i;
        while (j < s.size() && isWordChar(s[j])) ++j;
        const std::string_view w = s.substr(i, j - i);
        const char* g = greek(w);
        out += g ? std::string(g) : std::string(w);
        i = j;
    }
    return out;
}

std::vector<FormulaRun> formulaLine(std::string_view s) {
    std::vector<FormulaRun> runs;
    auto add = [&](const std::string& text, FormulaRun::Kind kind) {
        if (text.empty()) return;
        if (kind == FormulaRun::Normal && !runs.empty() && runs.back().kind == FormulaRun::Normal) runs.back().text += text;
        else runs.push_back({text, kind});
    };
    size_t i = 0;
    while (i < s.size()) {
        const char c = s[i];
        if (isWordChar(c) && (i == 0 || !isWordChar(s[i - 1]))) {
            size_t j = i;
            while (j < s.size() && isWordChar(s[j])) ++j;
            const std::string_view word = s.substr(i, j - i);
            const char* g = greek(word);
            add(g ? std::string(g) : std::string(word), FormulaRun::Normal);
            // A subscript: after a one-letter or Greek name, up to 4 letters or digits, then a word's end.
            const bool base = g || word.size() == 1;
            if (base && j + 1 < s.size() && s[j] == '_' && isWordChar(s[j + 1])) {
                size_t k = j + 1;
                while (k < s.size() && isWordChar(s[k])) ++k;
                if (k - (j + 1) <= 4 && (k == s.size() || s[k] != '_')) {
                    add(greekWords(s.substr(j + 1, k - (j + 1))), FormulaRun::Sub);
                    j = k;
                }
            }
            i = j;
            continue;
        }
        if (c == '^' && i > 0 && s[i - 1] != ' ' && i + 1 < s.size()) {
            size_t k = i + 1;
            if (s[k] == '{') {
                const size_t end = s.find('}', k);
                if (end != std::string_view::npos) {
                    add(greekWords(s.substr(k + 1, end - k - 1)), FormulaRun::Sup);
                    i = end + 1;
                    continue;
                }
            } else if (isWordChar(s[k]) || s[k] == '-') {
                size_t e = k + 1;
                while (e < s.size() && (isWordChar(s[e]) || s[e] == '_')) ++e;
                add(greekWords(s.substr(k, e - k)), FormulaRun::Sup);
                i = e;
                continue;
            }
        }
        if (c == '.' && i > 0 && i + 1 < s.size() && s[i - 1] == ' ' && s[i + 1] == ' ') {
            add("\u00b7", FormulaRun::Normal);
            ++i;
            continue;
        }
        add(std::string(1, c), FormulaRun::Normal);
        ++i;
    }
    return runs;
}

}  // namespace

std::vector<std::vector<FormulaRun>> formulaLines(std::string_view ascii) {
    std::vector<std::vector<FormulaRun>> lines;
    size_t start = 0;
    while (start <= ascii.size()) {
        size_t end = ascii.find('\n', start);
        if (end == std::string_view::npos) end = ascii.size();
        lines.push_back(formulaLine(ascii.substr(start, end - start)));
        start = end + 1;
    }
    return lines;
}

void formulaText(std::string_view ascii) {
    ImFont* font = ImGui::GetFont();
    const float size = ImGui::GetFontSize();
    ImFont* script = scriptFont();
    const float small = script ? script->FontSize : 0.7f * size;
    if (!script) script = font;
    const ImU32 colour = ImGui::GetColorU32(ImGuiCol_Text);
    ImDrawList* list = ImGui::GetWindowDrawList();
    for (const std::vector<FormulaRun>& line : formulaLines(ascii)) {
        const ImVec2 start = ImGui::GetCursorScreenPos();
        float x = start.x;
        bool lowered = false;
        for (const FormulaRun& r : line) {
            const float s = r.kind == FormulaRun::Normal ? size : small;
            // A subscript's top at 45% of the line (its baseline below the text's), a superscript's at the top.
            const float y = start.y + (r.kind == FormulaRun::Sub ? 0.45f * size : r.kind == FormulaRun::Sup ? -0.05f * size : 0.0f);
            const char* b = r.text.data();
            const char* e = b + r.text.size();
            ImFont* f = r.kind == FormulaRun::Normal ? font : script;
            list->AddText(f, s, ImVec2(x, y), colour, b, e);
            x += f->CalcTextSizeA(s, FLT_MAX, 0.0f, b, e).x;
            lowered |= r.kind == FormulaRun::Sub;
        }
        ImGui::Dummy(ImVec2(x - start.x, size * (lowered ? 1.2f : 1.0f)));
    }
}

void formulaTooltip(std::string_view ascii) {
    if (!ImGui::IsItemHovered()) return;
    ImGui::BeginTooltip();
    formulaText(ascii);
    ImGui::EndTooltip();
}

}  // namespace sp
