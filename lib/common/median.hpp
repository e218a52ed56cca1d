#pragma once
// The median every reported statistic uses: the middle value, or the mean of
// the two middle ones for an even count; NaN entries (unplanned steps)
// ignored; kNoData when nothing is left. Percentiles elsewhere are by
// nearest rank (runner/backends/sim_seed_stats.hpp).

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/no_data.hpp"

namespace pab {

inline double median(std::vector<double> values) {
  std::erase_if(values, [](double v) { return std::isnan(v); });
  if (values.empty()) return kNoData;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(values.begin(), mid));
}

}  // namespace pab
