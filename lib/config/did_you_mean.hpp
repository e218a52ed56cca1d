#pragma once
// Suggestions for misspelt names ("kapa" -> "kappa"), used by every error that
// rejects a name: unknown keys, enum values, experiments, robots, backends.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace pab::config {

// Edit distance with adjacent transpositions (optimal string alignment;
// case-sensitive).
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to `name` if it is close enough to be a likely typo:
// at most a third of the longer name's length, and at least one edit fewer
// than rewriting it entirely.
std::optional<std::string> closestMatch(std::string_view name,
                                        std::span<const std::string> candidates);

// "a, b, c"
std::string joinNames(std::span<const std::string> names);

// " (did you mean 'kappa'?)" or "; expected one of: a, b, c".
std::string suggestionSuffix(std::string_view name, std::span<const std::string> candidates);

}  // namespace pab::config
