// Step statistics: values over the counted steps, and "no data" (NaN), never
// 0, when there are none to count, so a run that fell before its first
// counted step cannot pass a bound as if it had landed perfectly.
#include "control/step_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pab::control {
namespace {

StepRecord planned(double t, double x, double y) {
  StepRecord r;
  r.planned = true;
  r.time = t;
  r.planned_landing = {x, y};
  r.foot_position = {x, y, 0.0};
  return r;
}

TEST(StepMetrics, NoStepsIsNoDataNotZero) {
  const StepSummary s = StepMetrics{}.summarize(0);
  EXPECT_EQ(s.steps, 0);
  for (double v : {s.median_landing_error, s.median_landing_error_within_reach, s.median_landing_error_estimated,
                   s.max_landing_error, s.max_lateral_velocity, s.max_forward_velocity, s.cadence})
    EXPECT_TRUE(std::isnan(v));
}

TEST(StepMetrics, StepsBeforeTheSkipCountOnlyForCadence) {
  StepMetrics m;
  m.add(planned(1.0, 0.0, 0.1), {0.0, 0.13, 0.0}, {0.0, 0.0}, {0.0, 0.2});
  m.add(planned(1.4, 0.0, -0.1), {0.0, -0.1, 0.0}, {0.0, 0.0}, {0.0, -0.1});
  const StepSummary skipped = m.summarize(2);
  EXPECT_TRUE(std::isnan(skipped.median_landing_error));
  EXPECT_TRUE(std::isnan(skipped.max_lateral_velocity));
  EXPECT_DOUBLE_EQ(skipped.cadence, 1.0 / 0.4);
  const StepSummary all = m.summarize(0);
  EXPECT_DOUBLE_EQ(all.max_landing_error, 0.03);
  EXPECT_DOUBLE_EQ(all.median_landing_error, 0.5 * (0.03 + 0.0));
  EXPECT_DOUBLE_EQ(all.max_lateral_velocity, 0.2);
}

TEST(StepMetrics, UnplannedStepsHaveNoLandingError) {
  StepMetrics m;
  StepRecord r;  // the planner did not run (e.g. a swing cut short before half time)
  r.time = 1.0;
  m.add(r, {0.0, 0.1, 0.0}, {0.0, 0.0}, {0.0, 0.05});
  const StepSummary s = m.summarize(0);
  EXPECT_TRUE(std::isnan(s.median_landing_error));
  EXPECT_TRUE(std::isnan(s.max_landing_error));
  EXPECT_DOUBLE_EQ(s.max_lateral_velocity, 0.05);
  EXPECT_TRUE(std::isnan(s.cadence));  // one step: no interval
}

}  // namespace
}  // namespace pab::control
