#pragma once
// The lateral velocity of a typical short stretch of walking. The paper's
// Fig. 7(b) is "an example phase path of four steps from a 50 step run" whose
// velocity "is bounded within 0.1 m/s"; the run's largest velocity is a
// different, stricter number. Without choosing the example: the largest
// |velocity| of every run of `window` consecutive foot switches, and the
// median of those (the typical four-step phase path).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "backends/sim_seed_stats.hpp"
#include "common/no_data.hpp"

namespace pab::runner {

inline constexpr int kPaperPhasePathSteps = 4;  // [steps] Fig. 7(a) and 7(b) each show four steps

// abs_velocity: |velocity| at consecutive switches (a window of four spans
// three steps), or each step's peak over its ticks (a window of four spans
// four whole steps: the continuous phase path). NaN (no data) when fewer
// than `window` values.
inline double typicalWindowPeak(const std::vector<double>& abs_velocity, int window = kPaperPhasePathSteps) {
  const auto w = static_cast<std::size_t>(window);
  if (window < 1 || abs_velocity.size() < w) return kNoData;
  std::vector<double> peaks;
  peaks.reserve(abs_velocity.size() - w + 1);
  for (std::size_t i = 0; i + w <= abs_velocity.size(); ++i)
    peaks.push_back(*std::max_element(abs_velocity.begin() + static_cast<std::ptrdiff_t>(i),
                                      abs_velocity.begin() + static_cast<std::ptrdiff_t>(i + w)));
  return median(std::move(peaks));
}

}  // namespace pab::runner
