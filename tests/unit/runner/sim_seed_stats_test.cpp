// The per-seed statistics behind the closed-loop claims, against a sort-based
// nearest-rank quantile and hand-counted maxima.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "backends/sim_seed_stats.hpp"

namespace {

using pab::runner::quantile;
using pab::runner::SeedStats;

// Nearest rank: the ceil(q n)-th smallest (1-based), the smallest for q = 0.
double sortedQuantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t rank = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q * v.size())));
  return v[rank - 1];
}

TEST(SimSeedStats, QuantileIsTheNearestRank) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 2, 3, 10, 101}) {
    std::vector<double> v(static_cast<std::size_t>(n));
    for (double& x : v) x = u(rng);
    for (double q : {0.0, 0.1, 0.5, 0.9, 1.0}) EXPECT_EQ(quantile(v, q), sortedQuantile(v, q)) << n << " " << q;
  }
  EXPECT_EQ(quantile({1.0, NAN, 3.0, 2.0}, 0.5), 2.0);  // NaN (unplanned step) ignored
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));      // nothing: no data
  EXPECT_TRUE(std::isnan(quantile({NAN, NAN}, 0.5)));
}

// pab::median (common/median.hpp, also StepSummary's): the middle value, or the
// mean of the two middle ones, against a sort; NaN ignored.
TEST(SimSeedStats, MedianIsTheMiddleOrTheMeanOfTheTwoMiddleValues) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 2, 3, 4, 10, 101}) {
    std::vector<double> v(static_cast<std::size_t>(n));
    for (double& x : v) x = u(rng);
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t h = sorted.size() / 2;
    const double expected = n % 2 ? sorted[h] : 0.5 * (sorted[h - 1] + sorted[h]);
    EXPECT_DOUBLE_EQ(pab::median(v), expected) << n;
  }
  EXPECT_EQ(pab::median({1.0, NAN, 3.0}), 2.0);
  EXPECT_TRUE(std::isnan(pab::median({})));
}

TEST(SimSeedStats, OnlyTicksOfCompletedStepsCount) {
  SeedStats s(16);
  s.tick(0.0, 0.2, 0.01, 0.2);   // error (0.01, 0)
  s.tick(0.0, -0.3, 0.0, -0.26); // error (0, 0.04)
  s.stepCompleted();
  s.tick(0.0, 2.0, 0.5, 0.0);    // a fall: no touch-down follows
  EXPECT_DOUBLE_EQ(s.peakLateralVelocity(), 0.3);
  EXPECT_DOUBLE_EQ(s.maxLateralEstimationError(), 0.01);
  EXPECT_NEAR(s.maxObservationError(), 0.04, 1e-15);
  EXPECT_NEAR(s.observationErrorQuantile(0.5), 0.01, 1e-15);
}

// The switch sample (the state after the completing tick) ends the step it
// closes: its step's peak covers it, whatever the ticks before it read. The
// next step's first tick is that same state; the estimate-based statistics
// have no estimate of it and do not change.
TEST(SimSeedStats, ASwitchSampleIsTheEndOfTheStepItCloses) {
  SeedStats s(16);
  s.tick(0.0, 0.2, 0.01, 0.2);
  s.switchSample(-0.5);  // faster than every tick of step 1
  s.stepCompleted();
  s.tick(0.0, -0.5, 0.0, -0.5);  // step 2 starts where step 1 ended
  s.tick(0.0, 0.1, 0.0, 0.1);
  s.switchSample(0.3);
  s.stepCompleted();
  s.tick(0.0, 0.3, 0.0, 0.3);
  s.switchSample(0.9);  // a fall: the step never completes
  EXPECT_EQ(s.stepPeakLateralVelocities(), (std::vector<double>{0.5, 0.5}));
  EXPECT_DOUBLE_EQ(s.peakLateralVelocity(), 0.5);
  EXPECT_DOUBLE_EQ(s.maxLateralEstimationError(), 0.01);
  EXPECT_NEAR(s.maxObservationError(), 0.01, 1e-15);
}

TEST(SimSeedStats, WithinReachKeepsTheTicksBeforeTheFirstStepBeyondReach) {
  SeedStats s(16);
  s.tick(0.0, 0.0, 0.01, 0.0);  // step 1: error 0.01
  s.stepCompleted();
  s.tick(0.0, 0.0, 0.03, 0.0);  // step 2: error 0.03
  s.stepCompleted();
  EXPECT_NEAR(s.observationErrorMedianWithinReach(), 0.02, 1e-15);  // none beyond reach yet: all, (0.01 + 0.03) / 2
  s.tick(0.0, 0.0, 0.5, 0.0);   // step 3, planned beyond reach: chasing
  s.reachLost();
  s.stepCompleted();
  s.tick(0.0, 0.0, 0.9, 0.0);   // step 4, beyond reach again: the first call counts
  s.reachLost();
  s.stepCompleted();
  EXPECT_NEAR(s.observationErrorMedianWithinReach(), 0.02, 1e-15);  // steps 1-2 only
  EXPECT_NEAR(s.observationErrorQuantile(1.0), 0.9, 1e-15);  // the whole run still has them
}

TEST(SimSeedStats, BeforeTheFirstCompletedStepEverythingIsNoData) {
  SeedStats s(16);
  s.tick(0.0, 2.0, 0.5, 0.0);  // fell before the first touch-down
  for (double v : {s.peakLateralVelocity(), s.maxLateralEstimationError(), s.maxObservationError(),
                   s.observationErrorQuantile(0.5)})
    EXPECT_TRUE(std::isnan(v));
}

}  // namespace

namespace {

// Each completed step's largest |ydot| over its own ticks, in order; the ticks
// of a step not completed (the fall) are in none.
TEST(SimSeedStats, StepPeaksAreEachStepsLargestVelocityOverItsTicks) {
  SeedStats s(16);
  for (double v : {0.05, -0.12, 0.08}) s.tick(0.0, v, 0.0, v);
  s.stepCompleted();
  for (double v : {0.02, 0.03}) s.tick(0.0, v, 0.0, v);
  s.stepCompleted();
  s.tick(0.0, -0.9, 0.0, -0.9);  // the fall: no step completes
  ASSERT_EQ(s.stepPeakLateralVelocities().size(), 2u);
  EXPECT_EQ(s.stepPeakLateralVelocities()[0], 0.12);
  EXPECT_EQ(s.stepPeakLateralVelocities()[1], 0.03);
  EXPECT_EQ(s.peakLateralVelocity(), 0.12);  // the same ticks, over the run
}

}  // namespace
