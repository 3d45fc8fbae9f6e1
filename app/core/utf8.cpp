#include "core/utf8.h"

namespace sp {

namespace {

// The length of the well-formed sequence at `i` (Unicode Table 3-7), or 0 when it is ill-formed;
// `bad` is then how many bytes the maximal ill-formed subsequence takes (at least 1).
size_t sequenceAt(std::string_view s, size_t i, size_t& bad) {
    const auto b = [&](size_t k) { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0x100u; };
    const unsigned c = b(i);
    bad = 1;
    if (c < 0x80) return 1;
    unsigned lo = 0x80, hi = 0xBF;
    size_t n = 0;
    if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        if (c == 0xE0) lo = 0xA0;
        if (c == 0xED) hi = 0x9F;  // no surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        if (c == 0xF0) lo = 0x90;
        if (c == 0xF4) hi = 0x8F;  // nothing past U+10FFFF
    } else {
        return 0;
    }
    for (size_t k = 1; k < n; ++k) {
        const unsigned x = b(i + k);
        const bool ok = k == 1 ? (x >= lo && x <= hi) : (x >= 0x80 && x <= 0xBF);
        if (!ok) {
            bad = k;
            return 0;
        }
    }
    return n;
}

}  // namespace

std::string validUtf8(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (size_t i = 0; i < s.size();) {
        size_t bad = 1;
        if (const size_t n = sequenceAt(s, i, bad)) {
            out.append(s.substr(i, n));
            i += n;
        } else {
            out += "\xEF\xBF\xBD";
            i += bad;
        }
    }
    return out;
}

bool isValidUtf8(std::string_view s) {
    for (size_t i = 0; i < s.size();) {
        size_t bad = 1;
        const size_t n = sequenceAt(s, i, bad);
        if (!n) return false;
        i += n;
    }
    return true;
}

}  // namespace sp
