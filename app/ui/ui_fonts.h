// The panels' font atlas at a UI scale: at 1, Dear ImGui's own 13-pixel font with DejaVu Sans merged in
// for the formulas' glyphs (Greek, the centred dot, super- and subscript digits, mathematical operators);
// above or below 1, DejaVu Sans itself at 14 x scale pixels, sharp at 2x. Without DejaVu
// (fonts-dejavu-core, installed by scripts/setup.sh) ImGui's font, scaled, and Greek shows as '?'.
// Builds the atlas on the CPU only; the window uploads it (window/ui_scale.h).
#pragma once

struct ImFont;

namespace sp {

inline constexpr const char* kDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Clears the current ImGui context's fonts and adds those for `scale`; returns whether DejaVu was found.
bool buildUiFonts(float scale);

// The font of the formulas' sub- and superscripts (ui/formula_text.h), null when DejaVu is missing.
ImFont* scriptFont();

}  // namespace sp
