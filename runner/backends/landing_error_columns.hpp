#pragma once
// The log's y_error_ columns: a step's lateral landing error split by cause
// (control/landing_error_parts.hpp), shared by the backends that log steps.

#include <limits>
#include <optional>
#include <vector>

#include "control/walking_controller.hpp"

namespace pab::runner {

// Appends base prediction, tilt, unfinished swing and tracking, then the
// estimation part when the backend knows the true foot (estimated minus true
// foot y). NaN for a swing that ended before the mid-swing plan.
inline void appendLateralErrorParts(const control::StepRecord& record, std::optional<double> estimation_y,
                                    std::vector<double>& row) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const control::LandingErrorParts& p = record.landing_error_parts;
  for (const Eigen::Vector2d& part : {p.base_prediction, p.tilt, p.unfinished_swing, p.tracking})
    row.push_back(record.planned ? part.y() : nan);
  if (estimation_y) row.push_back(record.planned ? *estimation_y : nan);
}

}  // namespace pab::runner
