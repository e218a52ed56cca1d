#include "control/step_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pab::control {

void StepMetrics::add(const StepRecord& record, const Eigen::Vector3d& actual_foot,
                      const Eigen::Vector2d& actual_com_position, const Eigen::Vector2d& actual_com_velocity) {
  StepSample s{record, actual_foot, actual_com_position, actual_com_velocity, 0.0};
  s.landing_error = record.planned ? (record.planned_landing - actual_foot.head<2>()).norm()
                                   : std::numeric_limits<double>::quiet_NaN();
  samples_.push_back(s);
}

StepSummary StepMetrics::summarize(int skip) const {
  StepSummary out;
  out.steps = static_cast<long>(samples_.size());
  std::vector<double> errors;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const StepSample& s = samples_[i];
    if (s.record.planned) ++out.planned_steps;
    if (static_cast<int>(i) < skip) continue;
    if (s.record.planned) {
      errors.push_back(s.landing_error);
      out.max_landing_error = std::max(out.max_landing_error, s.landing_error);
    }
    out.max_lateral_velocity = std::max(out.max_lateral_velocity, std::abs(s.actual_com_velocity.y()));
    out.max_forward_velocity = std::max(out.max_forward_velocity, std::abs(s.actual_com_velocity.x()));
  }
  if (!errors.empty()) {
    const auto mid = errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2);
    std::nth_element(errors.begin(), mid, errors.end());
    out.median_landing_error = *mid;
    if (errors.size() % 2 == 0) out.median_landing_error = 0.5 * (*mid + *std::max_element(errors.begin(), mid));
  }
  if (samples_.size() >= 2) {
    const double span = samples_.back().record.time - samples_.front().record.time;
    if (span > 0.0) out.cadence = static_cast<double>(samples_.size() - 1) / span;
  }
  return out;
}

}  // namespace pab::control
