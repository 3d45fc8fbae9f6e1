// File names made from names a user chose (a student's folder, a rubric test's name), for the files the
// program writes: safe on any file system, never a name the program keeps for itself, and reversible.
//
// portableFileName keeps A-Z a-z 0-9 '-' and '_' and writes every other byte as %HH (upper-case hex),
// a leading '_' included: "Zoë" -> "Zo%C3%AB", "a b" -> "a%20b", "grades.csv" -> "grades%2Ecsv",
// "_reference" -> "%5Freference"; "" -> "_". So two different names never share a file name (the
// mapping is one-to-one, decodeFileName undoes it), no result has a '.', a '/' or a leading '_', and
// the program's own files in the same folder ("grades.csv", "_reference/", "x.png", ".log") cannot be
// one of them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace sp {

std::string portableFileName(std::string_view name);
// The name portableFileName made `file` from; nullopt when `file` is not one it makes.
std::optional<std::string> decodeFileName(std::string_view file);

// A path's extension in lower case, with its dot: ".obj" for "a/B.OBJ", "" for none. What the readers
// and writers go by to tell a file's format.
std::string lowerExtension(const std::string& path);

}  // namespace sp
