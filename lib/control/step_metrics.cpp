#include "control/step_metrics.hpp"

#include "common/median.hpp"

#include <algorithm>
#include <cmath>

namespace pab::control {

void StepMetrics::add(const StepRecord& record, const Eigen::Vector3d& actual_foot,
                      const Eigen::Vector2d& actual_com_position, const Eigen::Vector2d& actual_com_velocity) {
  StepSample s{record, actual_foot, actual_com_position, actual_com_velocity, kNoData, kNoData};
  if (record.planned) {
    s.landing_error = (record.planned_landing - actual_foot.head<2>()).norm();
    s.landing_error_estimated = (record.planned_landing - record.foot_position.head<2>()).norm();
  }
  samples_.push_back(s);
}

StepSummary StepMetrics::summarize(int skip) const {
  StepSummary out;
  out.steps = static_cast<long>(samples_.size());
  std::vector<double> errors, errors_estimated, errors_within_reach;
  bool out_of_reach = false;
  bool any_after_skip = false;
  out.max_landing_error = out.max_lateral_velocity = out.max_forward_velocity = 0.0;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const StepSample& s = samples_[i];
    if (s.record.planned) ++out.planned_steps;
    if (static_cast<int>(i) < skip) continue;
    any_after_skip = true;
    out_of_reach = out_of_reach || (s.record.planned && (s.record.beyond_reach[0] || s.record.beyond_reach[1]));
    if (s.record.planned) {
      if (!out_of_reach) errors_within_reach.push_back(s.landing_error);
      errors.push_back(s.landing_error);
      errors_estimated.push_back(s.landing_error_estimated);
      out.max_landing_error = std::max(out.max_landing_error, s.landing_error);
    }
    out.max_lateral_velocity = std::max(out.max_lateral_velocity, std::abs(s.actual_com_velocity.y()));
    out.max_forward_velocity = std::max(out.max_forward_velocity, std::abs(s.actual_com_velocity.x()));
  }
  if (errors.empty()) out.max_landing_error = kNoData;
  if (!any_after_skip) out.max_lateral_velocity = out.max_forward_velocity = kNoData;
  out.median_landing_error = median(errors);
  out.median_landing_error_estimated = median(errors_estimated);
  out.median_landing_error_within_reach = median(errors_within_reach);
  out.steps_within_reach = static_cast<long>(errors_within_reach.size());
  out.cadence = kNoData;
  if (samples_.size() >= 2) {
    const double span = samples_.back().record.time - samples_.front().record.time;
    if (span > 0.0) out.cadence = static_cast<double>(samples_.size() - 1) / span;
  }
  return out;
}

}  // namespace pab::control
