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

}  // namespace sp
