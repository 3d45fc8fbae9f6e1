// The name the program was started as (argv[0]'s file name): "shader-playground" installed,
// "playground" in the build tree. Messages start with it, as Unix tools' do.
#pragma once

#include <string>

namespace sp {

void setProgramName(const char* argv0);
const std::string& programName();
// "NAME: ", the start of a message.
std::string programPrefix();

}  // namespace sp
