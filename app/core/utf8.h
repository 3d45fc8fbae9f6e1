// Text that every strict reader accepts: bytes that are not well-formed UTF-8 (a Latin-1 file
// name, a truncated sequence, an encoded surrogate as CESU-8 writes it, an overlong form) become
// U+FFFD, one for each maximal ill-formed subsequence, as Unicode's chapter 3 recommends.
#pragma once

#include <string>
#include <string_view>

namespace sp {

std::string validUtf8(std::string_view bytes);
bool isValidUtf8(std::string_view bytes);

}  // namespace sp
