#pragma once
// Per-seed statistics of a closed-loop run that the paper's claims are about
// (Sec. VI, Fig. 7), from ground truth and the estimate, tick by tick:
//  - the peak lateral base velocity (Fig. 7(a): case 1 over 0.5 m/s), over
//    the run and per step;
//  - the lateral estimation error (Fig. 7(c): case 1 over 0.05 m);
//  - the planner's observation error |(y, ydot)_est - (y, ydot)_true|, the
//    delta of Eq. 19, as nominal (median), 90th percentile and maximum.
// A tick counts only once the step it belongs to completes: the motion of a
// fall (after the last touch-down) is not the walking the claims describe.
// The nominal observation error is also kept over the ticks before the first
// step planned beyond the leg's reach (reachLost()): from there on the robot
// chases a foothold it cannot reach, which is its fall, not its walking.

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "common/median.hpp"
#include "common/no_data.hpp"

namespace pab::runner {

// q-quantile (0..1) by nearest rank; NaN entries ignored; NaN (no data) when
// nothing is left.
inline double quantile(std::vector<double> values, double q) {
  std::erase_if(values, [](double v) { return std::isnan(v); });
  if (values.empty()) return kNoData;
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size()))) - (q > 0.0 ? 1 : 0);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// Medians are pab::median (common/median.hpp): the mean of the two middle
// values for an even count, as every reported median.

// The paper's "nominal" error is a typical value (Sec. VI: landing errors
// "typically less than 0.015 m", "nominal foot landing locations of 0.015 m"
// fed to the analysis): the median. The 90th percentile is reported beside it.
// (The landing median is control::StepSummary's.)
inline constexpr double kHighQuantile = 0.9;
inline constexpr double kLowQuantile = 0.1;  // the other end of a 10-90 % spread

class SeedStats {
 public:
  // expected_ticks: walking ticks of one seed, so the run loop seldom reallocates.
  explicit SeedStats(std::size_t expected_ticks) {
    pending_observation_.reserve(1024);  // one step is ~560 ticks at 1500 Hz
    observation_.reserve(expected_ticks);
    step_peak_velocity_.reserve(1024);
  }

  // One tick of walking (after release): true and estimated base y, ydot.
  void tick(double y, double ydot, double est_y, double est_ydot) {
    pending_peak_velocity_ = std::max(pending_peak_velocity_, std::abs(ydot));
    pending_estimation_error_ = std::max(pending_estimation_error_, std::abs(est_y - y));
    pending_observation_.push_back(std::hypot(est_y - y, est_ydot - ydot));
  }
  // The step completing now was planned beyond reach: the ticks counted so
  // far are the walking within reach. Only the first call counts.
  void reachLost() {
    if (!within_reach_ticks_) within_reach_ticks_ = observation_.size();
  }
  // The true |ydot| of the switch sample (the base after the tick that
  // completed the step, what the switch-sampled metrics read): the end of the
  // step it closes. tick() sees each state before its step, so without this
  // a step's peak would miss its own switch, which would count only as the
  // next step's first tick (lost at a fall). Call before stepCompleted().
  void switchSample(double ydot) { pending_peak_velocity_ = std::max(pending_peak_velocity_, std::abs(ydot)); }
  // A step completed: the ticks since the last one count.
  void stepCompleted() {
    peak_velocity_ = std::max(peak_velocity_, pending_peak_velocity_);
    step_peak_velocity_.push_back(pending_peak_velocity_);
    estimation_error_ = std::max(estimation_error_, pending_estimation_error_);
    observation_.insert(observation_.end(), pending_observation_.begin(), pending_observation_.end());
    pending_observation_.clear();
    pending_peak_velocity_ = pending_estimation_error_ = 0.0;
  }

  // Over the ticks up to the last completed step; NaN (no data) before the first.
  double peakLateralVelocity() const { return observation_.empty() ? kNoData : peak_velocity_; }  // [m/s]
  double maxLateralEstimationError() const { return observation_.empty() ? kNoData : estimation_error_; }  // [m]
  double observationErrorQuantile(double q) const { return quantile(observation_, q); }
  // The median over the ticks before the first step beyond reach (all of
  // them when none was).
  double observationErrorMedianWithinReach() const {
    if (!within_reach_ticks_) return median(observation_);
    return median({observation_.begin(), observation_.begin() + static_cast<std::ptrdiff_t>(*within_reach_ticks_)});
  }
  // The largest |ydot| of the true base over each completed step's ticks (from
  // the previous touch-down, or the release, to its own, its switch sample
  // included), in step order: the continuous phase path that Fig. 7(b) draws,
  // not only its samples at the switches, so never below them.
  const std::vector<double>& stepPeakLateralVelocities() const { return step_peak_velocity_; }
  double maxObservationError() const {
    return observation_.empty() ? kNoData : *std::max_element(observation_.begin(), observation_.end());
  }

 private:
  double peak_velocity_ = 0.0, estimation_error_ = 0.0;
  double pending_peak_velocity_ = 0.0, pending_estimation_error_ = 0.0;
  std::vector<double> pending_observation_, observation_, step_peak_velocity_;
  std::optional<std::size_t> within_reach_ticks_;
};

}  // namespace pab::runner
