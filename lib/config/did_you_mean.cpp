#include "config/did_you_mean.hpp"

#include <algorithm>
#include <vector>

namespace pab::config {

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closestMatch(std::string_view name,
                                        std::span<const std::string> candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& candidate : candidates) {
    const std::size_t d = editDistance(name, candidate);
    const std::size_t longer = std::max(name.size(), candidate.size());
    if (d * 3 > std::max<std::size_t>(longer, 3) || d >= longer) continue;
    if (!best || d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

std::string joinNames(std::span<const std::string> names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

std::string suggestionSuffix(std::string_view name, std::span<const std::string> candidates) {
  if (auto match = closestMatch(name, candidates)) return " (did you mean '" + *match + "'?)";
  if (candidates.empty()) return "";
  return "; expected one of: " + joinNames(candidates);
}

}  // namespace pab::config
