#pragma once
// "No data": the value of a statistic over nothing (a run that fell before
// the steps it needs, a median of no samples). NaN, never 0, so it cannot pass
// a bound as if it were a perfect measurement; summary.json writes it as null
// and the commands print it as "no data".

#include <limits>

namespace pab {

inline constexpr double kNoData = std::numeric_limits<double>::quiet_NaN();

}  // namespace pab
