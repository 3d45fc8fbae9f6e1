// FNV-1a, 64 bits: a content hash for "did these bytes change?" (file
// contents for live reload, ImGui draw data for the UI layer). Not for
// anything adversarial. Whole 64-bit words are mixed at once for speed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace sp {

struct Fnv1a {
    uint64_t h = 1469598103934665603ull;

    void bytes(const void* p, size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        size_t i = 0;
        for (; i + 8 <= n; i += 8) {
            uint64_t w;
            std::memcpy(&w, b + i, 8);
            h = (h ^ w) * 1099511628211ull;
        }
        for (; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    }
    template <typename T>
    void value(const T& v) { bytes(&v, sizeof v); }
};

}  // namespace sp
