// Formulas in the course's notation, drawn as a reader expects them: the ASCII that the schema's docs and
// docs/presets.md use ("alpha_d (n . u_l)+ C_l C_o", "(u_r . u_v)+^s") shown with Greek letters,
// subscripts, superscripts and a centred dot (α_d (n · u_l)+ C_l C_o with l, o, d lowered and smaller).
// The glyphs come from DejaVu Sans (ui_fonts.h merges them into the font at every UI scale).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sp {

struct FormulaRun {
    enum Kind { Normal, Sub, Sup };
    std::string text;  // UTF-8
    Kind kind = Normal;
    bool operator==(const FormulaRun& o) const { return text == o.text && kind == o.kind; }
};

// One vector of runs per line of `ascii`. Greek names (alpha, beta, gamma, delta, epsilon, theta, lambda,
// mu, pi, rho, sigma, phi, omega) become letters when they are whole words; `_x` after a one-letter or
// Greek name is a subscript of up to 4 letters or digits (so key names such as toon_levels stay as they
// are); `^x` is a superscript (a word, a number, or {...}); " . " is " · ". Linear in the text's length.
std::vector<std::vector<FormulaRun>> formulaLines(std::string_view ascii);

// Draws the text at the cursor with ImGui, a line per line (subscripts and superscripts at 70% size).
void formulaText(std::string_view ascii);

// formulaText in a tooltip, when the last item is hovered.
void formulaTooltip(std::string_view ascii);

// formulaText wrapped between words only (a number is never cut), in the window's width; lines after the
// first start at `indent` (window x). `disabled`: in the disabled text colour.
void wrappedFormula(std::string_view ascii, float indent, bool disabled = false);

// The same notation as plain UTF-8, for text that is not drawn by formulaText (--probe's JSON): Greek
// letters, " · ", a sub- or superscript as Unicode's sub- or superscript letters where every one of its
// characters has one (C_l: Cₗ, ^2: ²), else kept as _x or ^x (α_d), and the positive part ")+" as ")₊".
std::string notationText(std::string_view ascii);

}  // namespace sp
