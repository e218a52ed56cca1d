#pragma once
// The log's y_error_ columns: a step's lateral landing error split by cause
// (control/landing_error_parts.hpp), shared by the backends that log steps.

#include <array>
#include <cmath>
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

// A step's parts, in the names' order: the record's four and the
// estimation part given (estimated minus true foot y).
inline std::array<double, kLateralErrorPartNames.size()> lateralErrorParts(const control::StepRecord& record,
                                                                           double estimation_y) {
  const control::LandingErrorParts& p = record.landing_error_parts;
  return {p.base_prediction.y(), p.tilt.y(), p.unfinished_swing.y(), p.tracking.y(), estimation_y};
}

// The estimation part of a simulated step, which knows the true foot.
inline double estimationPartY(const control::StepSample& sample) {
  return sample.record.foot_position.y() - sample.actual_foot.y();
}

// Appends the parts to a log row: all five when the backend knows the true
// foot (estimation_y), else the first four. NaN for a swing that ended before
// the mid-swing plan.
inline void appendLateralErrorParts(const control::StepRecord& record, std::optional<double> estimation_y,
                                    std::vector<double>& row) {
  const auto parts = lateralErrorParts(record, estimation_y.value_or(0.0));
  const std::size_t count = estimation_y ? parts.size() : parts.size() - 1;
  for (std::size_t k = 0; k < count; ++k) row.push_back(record.planned ? parts[k] : std::nan(""));
}

// RMS of each part over the planned steps from `first`; no data for a part
// without a step.
inline void rmsLateralErrorParts(const std::vector<control::StepSample>& samples, std::size_t first,
                                 double (&rms)[kLateralErrorPartNames.size()]) {
  double sum[kLateralErrorPartNames.size()] = {};
  int count = 0;
  for (std::size_t i = first; i < samples.size(); ++i) {
    if (!samples[i].record.planned) continue;
    const auto parts = lateralErrorParts(samples[i].record, estimationPartY(samples[i]));
    for (std::size_t k = 0; k < parts.size(); ++k) sum[k] += parts[k] * parts[k];
    ++count;
  }
  for (std::size_t k = 0; k < kLateralErrorPartNames.size(); ++k)
    rms[k] = count > 0 ? std::sqrt(sum[k] / count) : std::nan("");
}

}  // namespace pab::runner
