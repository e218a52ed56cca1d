#pragma once
// The log's y_error_ columns: a step's lateral landing error split by cause
// (control/landing_error_parts.hpp), shared by the backends that log steps.

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "backend.hpp"
#include "control/step_metrics.hpp"
#include "control/walking_controller.hpp"

namespace pab::runner {

// The columns' descriptions, in appendLateralErrorParts' order; the
// estimation part only for a backend that knows the true foot.
// The columns' names, in appendLateralErrorParts' order (pab analyze landing
// reads them back); the last only where the backend knows the true foot.
inline constexpr std::array<const char*, 5> kLateralErrorPartNames = {
    "y_error_base_prediction", "y_error_tilt", "y_error_unfinished_swing", "y_error_joint_tracking",
    "y_error_estimation"};

// Their descriptions; the estimation part only for a backend that knows the
// true foot.
inline std::vector<LogColumn> lateralErrorPartColumns(bool with_estimation) {
  const char* const what[5] = {
      "of planned_y - foot_y, the part from the base not being where the swing's IK placed it, by default the "
      "planner's predicted base (control/landing_error_parts.hpp; the y_error_ columns add up to planned_y - foot_y; "
      "nan when the swing ended before the mid-swing plan)",
      "of planned_y - foot_y, the part from the base's tilt that the swing adjustment (Eq. 31) left",
      "of planned_y - foot_y, the part from the contact switch ending the swing before its trajectory did",
      "of planned_y - foot_y, the part from the joints not following their last command",
      "of planned_y - foot_y, the estimated swing foot y less the true one (the truth a tick later, after the "
      "simulator's step)"};
  std::vector<LogColumn> columns;
  for (std::size_t k = 0; k < (with_estimation ? 5u : 4u); ++k)
    columns.push_back({kLateralErrorPartNames[k], "m", what[k]});
  return columns;
}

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

// RMS of each part over the planned steps from `first` (the estimation part
// from each sample's true foot); no data for a part without a step.
inline void rmsLateralErrorParts(const std::vector<control::StepSample>& samples, std::size_t first,
                                 double (&rms)[kLateralErrorPartNames.size()]) {
  static_assert(kLateralErrorPartNames.size() == 5, "the parts below, in the names' order");
  double sum[5] = {};
  int count = 0;
  for (std::size_t i = first; i < samples.size(); ++i) {
    const control::StepSample& s = samples[i];
    if (!s.record.planned) continue;
    const control::LandingErrorParts& p = s.record.landing_error_parts;
    const double part[5] = {p.base_prediction.y(), p.tilt.y(), p.unfinished_swing.y(), p.tracking.y(),
                            s.record.foot_position.y() - s.actual_foot.y()};
    for (int k = 0; k < 5; ++k) sum[k] += part[k] * part[k];
    ++count;
  }
  for (int k = 0; k < 5; ++k)
    rms[k] = count > 0 ? std::sqrt(sum[k] / count) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace pab::runner
