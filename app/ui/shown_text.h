// Text a user controls (a preset's title and description, labels, messages, file names), bounded before
// ImGui draws it. ImGui's draw lists index vertices with 16 bits: one text call of more than about
// 16,000 glyphs (4 vertices each) trips `_VtxCurrentIdx < (1<<16)` and aborts the program, window and
// headless labels alike. shownText keeps at most `max_glyphs` code points, cut at a UTF-8 boundary,
// then says how much was left out; 4,000 glyphs is 16,000 vertices, a quarter of what one call may take.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sp {

inline constexpr size_t kMaxShownGlyphs = 4000;  // a description, a message
inline constexpr size_t kMaxTitleGlyphs = 200;   // one heading
inline constexpr size_t kMaxLookAtGlyphs = 400;  // "one line" under the description

std::string shownText(std::string_view text, size_t max_glyphs = kMaxShownGlyphs);

}  // namespace sp
