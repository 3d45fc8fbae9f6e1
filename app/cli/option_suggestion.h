// "--preest: did you mean --preset?": the known option nearest to a mistyped one.
#pragma once

#include <string>
#include <vector>

namespace sp {

// Levenshtein distance (insert, delete, substitute, each 1), iterative, O(|a| |b|); words over 64
// characters count as far from everything.
int editDistance(const std::string& a, const std::string& b);

// The option of `known` nearest to `typed`, when it is near enough to be a typo (distance at most
// a third of its length, at least 1; or `typed` is a prefix of exactly one); "" otherwise.
std::string nearestOption(const std::string& typed, const std::vector<std::string>& known);

}  // namespace sp
