#include <gtest/gtest.h>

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

TEST(Expectations, AMetricTheBackendLacksIsAProgrammingError) {
  Expectations e;
  e.max_step = 1.0;
  EXPECT_THROW(evaluate(e, Metrics{}), std::logic_error);
}

}  // namespace
