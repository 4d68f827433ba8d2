#pragma once
// "Did you mean …?" for mistyped names.

#include <string>
#include <vector>

namespace meshq {
namespace cli {

// The candidate closest to `name` by case-insensitive edit distance (Levenshtein), or "" if even
// the closest one differs in more than a third of its characters.
std::string closestName(const std::string& name, const std::vector<std::string>& candidates);

} // namespace cli
} // namespace meshq
