#pragma once
// Per-step metrics of a walking run (paper Sec. VI, Fig. 7): landing error
// (planned vs actual foot position), CoM (base) state at the foot switch, the
// lateral velocity bound. Collected outside the real-time tick (add() grows a
// vector), from the controller's StepRecord and the actual foot and base
// state (ground truth in simulation, the estimate on hardware).

#include <vector>

#include <Eigen/Core>

#include "common/no_data.hpp"

#include "control/walking_controller.hpp"

namespace pab::control {

struct StepSample {
  StepRecord record;
  Eigen::Vector3d actual_foot = Eigen::Vector3d::Zero();          // m, world, swing foot at touch-down
  Eigen::Vector2d actual_com_position = Eigen::Vector2d::Zero();  // m, base at the switch
  Eigen::Vector2d actual_com_velocity = Eigen::Vector2d::Zero();  // m/s
  // m, |planned - actual| in x-y; NaN when the planner did not run this swing.
  double landing_error = 0.0;
  // m, |planned - estimated foot| in x-y (the controller's own frame: without
  // the estimator's drift); NaN when the planner did not run.
  double landing_error_estimated = 0.0;
};

// A statistic over no steps is NaN ("no data"), never 0: a run that fell
// before its first counted step must not read as one that landed perfectly.
struct StepSummary {
  long steps = 0;
  long planned_steps = 0;
  double median_landing_error = kNoData;  // m, over planned steps after `skip`
  // m, the same median over the steps after `skip` that came before the
  // first one whose target was beyond the leg's reach (StepRecord::
  // beyond_reach): from there on the state has left what one step can
  // recover, the fall has begun and the foot chases a point it cannot reach.
  // Equals median_landing_error when no target was; NaN when no step qualifies.
  double median_landing_error_within_reach = kNoData;
  long steps_within_reach = 0;  // planned steps that median is over
  double max_landing_error = kNoData;     // m
  double median_landing_error_estimated = kNoData;  // m, planned vs estimated foot
  double max_lateral_velocity = kNoData;  // m/s, max |ydot| at the switches after `skip`
  double max_forward_velocity = kNoData;  // m/s, max |xdot| at the switches after `skip`
  double cadence = kNoData;               // steps/s over the recorded steps (2 or more)
};

class StepMetrics {
 public:
  void add(const StepRecord& record, const Eigen::Vector3d& actual_foot, const Eigen::Vector2d& actual_com_position,
           const Eigen::Vector2d& actual_com_velocity);
  const std::vector<StepSample>& samples() const { return samples_; }
  // Statistics over the steps after the first `skip` (the paper's bound is
  // stated after the start transient; the task's "after step 10").
  StepSummary summarize(int skip = 10) const;

 private:
  std::vector<StepSample> samples_;
};

}  // namespace pab::control
