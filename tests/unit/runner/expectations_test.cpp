#include <gtest/gtest.h>

#include <cmath>

#include "expectations.hpp"

namespace {

using namespace pab::runner;

Metrics sample() {
  Metrics m;
  m.set("min_steps_completed", 50);
  m.set("survival_rate", 0.75);
  m.set("max_abs_ydot", 0.1);
  m.set("max_abs_y", 0.02);
  m.set("max_step", 0.3);
  m.set("analysis_ball_inside_feasible", 1);
  return m;
}

TEST(Expectations, UnsetExpectationsAreNotChecked) { EXPECT_TRUE(evaluate({}, sample()).empty()); }

TEST(Expectations, BoundsAreInclusiveAndEachVerdictIsReported) {
  Expectations e;
  e.min_steps = 50;              // == passes
  e.max_lateral_velocity = 0.1;  // == passes
  e.max_survival_rate = 0.5;     // 0.75 fails
  e.ball_inside_feasible = true;
  const auto v = evaluate(e, sample());
  ASSERT_EQ(v.size(), 4u);
  EXPECT_TRUE(v[0].passed);
  EXPECT_EQ(v[0].key, "expect.min_steps");
  EXPECT_EQ(v[1].key, "expect.max_survival_rate");
  EXPECT_FALSE(v[1].passed);
  EXPECT_EQ(v[1].value, 0.75);
  EXPECT_TRUE(v[2].passed);
  EXPECT_TRUE(v[3].passed);
  EXPECT_FALSE(allPassed(v));
  e.min_steps = 51;
  e.max_survival_rate.reset();
  e.ball_inside_feasible = false;
  const auto w = evaluate(e, sample());
  ASSERT_EQ(w.size(), 3u);
  EXPECT_FALSE(w[0].passed);
  EXPECT_FALSE(w[2].passed);  // ball inside, but expected outside
}

// NaN is a statistic over nothing (a run that fell before the steps it needs):
// no bound holds for it, whichever way it points.
TEST(Expectations, NoDataFailsEveryKindOfBound) {
  Metrics m = sample();
  for (const char* name : {"min_steps_completed", "max_abs_ydot", "analysis_ball_inside_feasible"})
    m.set(name, std::nan(""));
  Expectations e;
  e.min_steps = 0;
  e.max_lateral_velocity = 100.0;
  e.ball_inside_feasible = true;
  const auto v = evaluate(e, m);
  ASSERT_EQ(v.size(), 3u);
  for (const Verdict& x : v) EXPECT_FALSE(x.passed) << x.key;
  e.ball_inside_feasible = false;
  EXPECT_FALSE(evaluate(e, m).back().passed);
}

TEST(Expectations, AMetricTheBackendLacksIsAProgrammingError) {
  Expectations e;
  e.max_step = 1.0;
  EXPECT_THROW(evaluate(e, Metrics{}), std::logic_error);
}

}  // namespace

// The closed-loop claims (backend sim): each key reads its metric, and an
// upper bound on the fall step never passes when no seed fell (metric -1).
TEST(Expectations, ClosedLoopClaimsReadTheirMetrics) {
  Metrics m;
  m.set("min_fall_step", 4);
  m.set("max_fall_step", 6);
  m.set("min_peak_abs_ydot", 0.4);
  m.set("min_lateral_estimation_error", 0.03);
  m.set("max_lateral_estimation_error", 0.05);
  m.set("median_landing_error", 0.012);
  m.set("min_median_landing_error", 0.01);
  m.set("min_median_landing_error_within_reach", 0.048);
  m.set("median_landing_error_within_reach", 0.053);
  Expectations e;
  e.min_fall_step = 3;
  e.max_fall_step = 6;
  e.min_peak_lateral_velocity = 0.5;    // 0.4 fails
  e.min_lateral_estimation_error = 0.03;
  e.max_lateral_estimation_error = 0.04;  // 0.05 fails
  e.min_median_landing_error = 0.01;
  e.max_median_landing_error = 0.015;
  e.min_median_landing_error_within_reach = 0.01;
  e.max_median_landing_error_within_reach = 0.05;  // 0.053 (worst seed) fails
  m.set("median_seed_landing_error_within_reach", 0.04);
  e.min_median_seed_landing_error_within_reach = 0.041;  // 0.04 (median seed) fails
  e.max_median_seed_landing_error_within_reach = 0.05;
  const auto v = evaluate(e, m);
  ASSERT_EQ(v.size(), 11u);
  const bool expected[] = {true, true, false, true, false, true, true, true, false, false, true};
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i].passed, expected[i]) << v[i].key;
  EXPECT_EQ(v[4].value, 0.05);

  m.set("max_fall_step", -1);  // nothing fell: "falls by step 15" is false
  Expectations by_15;
  by_15.max_fall_step = 15;
  EXPECT_FALSE(evaluate(by_15, m).front().passed);
}
