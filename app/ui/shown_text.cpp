#include "ui/shown_text.h"

namespace sp {

std::string shownText(std::string_view text, size_t max_glyphs) {
    // Count code points (bytes that do not continue a UTF-8 sequence) up to the limit.
    size_t glyphs = 0, cut = 0;
    for (; cut < text.size(); ++cut) {
        const unsigned char c = static_cast<unsigned char>(text[cut]);
        if ((c & 0xC0) == 0x80) continue;
        if (glyphs == max_glyphs) break;
        ++glyphs;
    }
    if (cut >= text.size()) return std::string(text);
    size_t rest = 0;
    for (size_t i = cut; i < text.size(); ++i) rest += (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80;
    return std::string(text.substr(0, cut)) + "... (" + std::to_string(rest) + " more characters not shown)";
}

}  // namespace sp
