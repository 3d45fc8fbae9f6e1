// Writing files so that nothing a user wrote is ever lost: the bytes go to a
// temporary file in the target's directory, are flushed, and the temporary is
// renamed over the target. A crash or a full disk leaves the old file whole.
#pragma once

#include <string>
#include <string_view>

namespace sp {

// Throws std::runtime_error naming the path and the OS error on failure.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// The whole file as bytes; throws std::runtime_error naming the path.
std::string readFile(const std::string& path);

}  // namespace sp
