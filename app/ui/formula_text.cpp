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

namespace {

// A word of a formula: the runs between two spaces of its normal text.
using FormulaWord = std::vector<FormulaRun>;

std::vector<FormulaWord> formulaWords(const std::vector<FormulaRun>& line) {
    std::vector<FormulaWord> words(1);
    for (const FormulaRun& r : line) {
        if (r.kind != FormulaRun::Normal) {
            words.back().push_back(r);
            continue;
        }
        size_t at = 0;
        while (at <= r.text.size()) {
            const size_t space = r.text.find(' ', at);
            const size_t end = space == std::string::npos ? r.text.size() : space;
            if (end > at) words.back().push_back({r.text.substr(at, end - at), FormulaRun::Normal});
            if (space == std::string::npos) break;
            if (!words.back().empty()) words.emplace_back();
            at = space + 1;
        }
    }
    if (words.back().empty()) words.pop_back();
    return words;
}

}  // namespace

void wrappedFormula(std::string_view ascii, float indent, bool disabled) {
    ImFont* font = ImGui::GetFont();
    const float size = ImGui::GetFontSize();
    ImFont* script = scriptFont();
    const float small = script ? script->FontSize : 0.7f * size;
    if (!script) script = font;
    const ImU32 colour = ImGui::GetColorU32(disabled ? ImGuiCol_TextDisabled : ImGuiCol_Text);
    const float right = ImGui::GetWindowContentRegionMax().x;
    const float space = font->CalcTextSizeA(size, FLT_MAX, 0.0f, " ").x;
    auto width = [&](const FormulaRun& r) {
        return (r.kind == FormulaRun::Normal ? font : script)
            ->CalcTextSizeA(r.kind == FormulaRun::Normal ? size : small, FLT_MAX, 0.0f, r.text.data(), r.text.data() + r.text.size())
            .x;
    };
    bool first_line = true;
    for (const std::vector<FormulaRun>& line : formulaLines(ascii)) {
        if (!first_line) ImGui::SetCursorPosX(indent);
        bool first = true;
        for (const FormulaWord& word : formulaWords(line)) {
            float w = 0.0f;
            bool lowered = false;
            for (const FormulaRun& r : word) w += width(r), lowered |= r.kind == FormulaRun::Sub;
            if (!first) {
                ImGui::SameLine(0.0f, space);
                if (ImGui::GetCursorPosX() + w > right) {
                    ImGui::NewLine();
                    ImGui::SetCursorPosX(indent);
                }
            }
            const ImVec2 at = ImGui::GetCursorScreenPos();
            float x = at.x;
            for (const FormulaRun& r : word) {
                const float y = at.y + (r.kind == FormulaRun::Sub ? 0.45f * size : r.kind == FormulaRun::Sup ? -0.05f * size : 0.0f);
                ImGui::GetWindowDrawList()->AddText(r.kind == FormulaRun::Normal ? font : script,
                                                    r.kind == FormulaRun::Normal ? size : small, ImVec2(x, y), colour,
                                                    r.text.data(), r.text.data() + r.text.size());
                x += width(r);
            }
            ImGui::Dummy(ImVec2(w, size * (lowered ? 1.2f : 1.0f)));
            first = false;
        }
        if (first) ImGui::Dummy(ImVec2(0.0f, size));
        first_line = false;
    }
}

namespace {

// Unicode's sub- and superscript forms of the characters that have one; "" for the others.
const char* subscriptOf(char c) {
    static const char* const digits[10] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
    if (c >= '0' && c <= '9') return digits[c - '0'];
    switch (c) {
        case 'a': return "ₐ"; case 'e': return "ₑ"; case 'h': return "ₕ"; case 'i': return "ᵢ";
        case 'j': return "ⱼ"; case 'k': return "ₖ"; case 'l': return "ₗ"; case 'm': return "ₘ";
        case 'n': return "ₙ"; case 'o': return "ₒ"; case 'p': return "ₚ"; case 'r': return "ᵣ";
        case 's': return "ₛ"; case 't': return "ₜ"; case 'u': return "ᵤ"; case 'v': return "ᵥ";
        case 'x': return "ₓ"; case '+': return "₊"; case '-': return "₋";
        default: return "";
    }
}
const char* superscriptOf(char c) {
    static const char* const digits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    if (c >= '0' && c <= '9') return digits[c - '0'];
    switch (c) {
        case 'a': return "ᵃ"; case 'b': return "ᵇ"; case 'c': return "ᶜ"; case 'd': return "ᵈ";
        case 'e': return "ᵉ"; case 'f': return "ᶠ"; case 'g': return "ᵍ"; case 'h': return "ʰ";
        case 'i': return "ⁱ"; case 'j': return "ʲ"; case 'k': return "ᵏ"; case 'l': return "ˡ";
        case 'm': return "ᵐ"; case 'n': return "ⁿ"; case 'o': return "ᵒ"; case 'p': return "ᵖ";
        case 'r': return "ʳ"; case 's': return "ˢ"; case 't': return "ᵗ"; case 'u': return "ᵘ";
        case 'v': return "ᵛ"; case 'w': return "ʷ"; case 'x': return "ˣ"; case 'y': return "ʸ";
        case 'z': return "ᶻ"; case '+': return "⁺"; case '-': return "⁻";
        default: return "";
    }
}

// The run in Unicode script letters, or "" when one of its characters has none.
std::string scriptLetters(const std::string& text, bool sub) {
    std::string out;
    for (char c : text) {
        const char* g = sub ? subscriptOf(c) : superscriptOf(c);
        if (!*g) return "";
        out += g;
    }
    return out;
}

}  // namespace

std::string notationText(std::string_view ascii) {
    std::string out;
    bool first_line = true;
    for (const std::vector<FormulaRun>& line : formulaLines(ascii)) {
        if (!first_line) out += '\n';
        first_line = false;
        for (const FormulaRun& r : line) {
            if (r.kind == FormulaRun::Normal) {
                // The positive part, (x)+: a subscript plus, where a ')' ends a group and a space, '^' or the
                // end follows.
                for (size_t i = 0; i < r.text.size(); ++i) {
                    // " x " between two factors is a product.
                    if (r.text.compare(i, 3, " x ") == 0) {
                        out += " × ";
                        i += 2;
                        continue;
                    }
                    const bool plus = r.text[i] == '+' && i > 0 && r.text[i - 1] == ')' &&
                                      (i + 1 == r.text.size() || r.text[i + 1] == ' ' || r.text[i + 1] == '^');
                    out += plus ? std::string("₊") : std::string(1, r.text[i]);
                }
                continue;
            }
            const bool sub = r.kind == FormulaRun::Sub;
            const std::string letters = scriptLetters(r.text, sub);
            if (!letters.empty()) out += letters;
            else out += (sub ? "_" : "^") + (r.text.size() > 1 && !sub ? "{" + r.text + "}" : r.text);
        }
    }
    return out;
}

}  // namespace sp
