// Fall detection and per-step metrics against hand-computed values.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "control/fall_detector.hpp"
#include "control/step_metrics.hpp"

namespace pab::control {
namespace {

Eigen::VectorXd baseAt(double z, double roll, double pitch, double yaw) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(13);
  q[2] = z;
  const Eigen::Quaterniond r(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
  return q;
}

TEST(FallDetector, HeightAndTiltBoundsWithYawIgnored) {
  FallDetector upright;
  EXPECT_FALSE(upright.check(baseAt(0.89, 0.49, -0.49, 2.5), 1.0, 3));  // inside both tilt bounds, any yaw
  FallDetector rolled;
  EXPECT_TRUE(rolled.check(baseAt(0.89, 0.51, 0.0, 1.0), 2.0, 7));
  EXPECT_TRUE(rolled.status().tilted);
  EXPECT_EQ(rolled.status().step, 7);
  EXPECT_DOUBLE_EQ(rolled.status().time, 2.0);
  // Latched: the first detection is kept.
  EXPECT_TRUE(rolled.check(baseAt(0.89, 0.0, 0.0, 0.0), 3.0, 9));
  EXPECT_EQ(rolled.status().step, 7);
  FallDetector pitched;
  EXPECT_TRUE(pitched.check(baseAt(0.89, 0.0, -0.51, -2.0), 0.5, 1));
  FallDetector low;
  EXPECT_TRUE(low.check(baseAt(0.59, 0.0, 0.0, 0.0), 0.5, 1));
  EXPECT_TRUE(low.status().too_low);
  EXPECT_FALSE(low.status().tilted);
}

TEST(StepMetrics, WithinReachMedianStopsAtTheFirstTargetBeyondReachAfterTheSkip) {
  // Errors 0.5 (skipped, beyond reach: the release), 0.04, 0.06, 0.02, then a
  // target beyond reach (0.3) and one more step (0.2): within reach are the
  // three after the skip and before the beyond-reach one, median 0.04; the
  // plain median covers all five after the skip, 0.06.
  const double errors[6] = {0.5, 0.04, 0.06, 0.02, 0.3, 0.2};
  StepMetrics m;
  for (int k = 0; k < 6; ++k) {
    StepRecord r;
    r.step = k + 1;
    r.time = 0.37 * k;
    r.planned = true;
    r.beyond_reach = {false, k == 0 || k == 4};
    m.add(r, Eigen::Vector3d(errors[k], 0.0, 0.0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  }
  const StepSummary s = m.summarize(1);
  EXPECT_EQ(s.steps_within_reach, 3);
  EXPECT_DOUBLE_EQ(s.median_landing_error_within_reach, 0.04);
  EXPECT_DOUBLE_EQ(s.median_landing_error, 0.06);
  // Nothing beyond reach after the skip: the two medians agree.
  const StepSummary all = m.summarize(5);
  EXPECT_EQ(all.steps_within_reach, 1);
  EXPECT_DOUBLE_EQ(all.median_landing_error_within_reach, all.median_landing_error);
  // A beyond-reach target right after the skip leaves nothing: no data, no steps.
  const StepSummary none = m.summarize(4);
  EXPECT_EQ(none.steps_within_reach, 0);
  EXPECT_TRUE(std::isnan(none.median_landing_error_within_reach));
}

TEST(StepMetrics, LandingErrorMedianVelocityBoundAndCadence) {
  StepMetrics m;
  // 14 steps, 0.37 s apart; the first 10 are skipped by summarize(10).
  const double errors[14] = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.03, 0.01, 0.02, 0.04};
  for (int k = 0; k < 14; ++k) {
    StepRecord r;
    r.step = k + 1;
    r.time = 0.37 * k;
    r.planned = true;
    r.planned_landing = Eigen::Vector2d(0.1, 0.2);
    r.foot_position = Eigen::Vector3d(0.1, 0.2 + 0.001 * k, 0.0);  // estimated: off by 1 mm per step in y
    // Actual foot off by errors[k] along a 3-4-5 direction.
    const Eigen::Vector3d foot(0.1 + 0.6 * errors[k], 0.2 - 0.8 * errors[k], 0.0);
    const double vy = k < 10 ? 1.0 : 0.05 * (k - 9);  // 0.05, 0.10, 0.15, 0.20 after the skip
    m.add(r, foot, Eigen::Vector2d::Zero(), Eigen::Vector2d(-0.01, vy));
  }
  StepRecord unplanned;
  unplanned.time = 0.37 * 14;
  m.add(unplanned, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  EXPECT_TRUE(std::isnan(m.samples().back().landing_error));
  const StepSummary s = m.summarize(10);
  EXPECT_EQ(s.steps, 15);
  EXPECT_EQ(s.planned_steps, 14);
  EXPECT_NEAR(s.median_landing_error, 0.025, 1e-12);  // median of {0.03, 0.01, 0.02, 0.04}
  EXPECT_NEAR(s.max_landing_error, 0.04, 1e-12);
  EXPECT_NEAR(s.median_landing_error_estimated, 0.0115, 1e-12);  // median of {0.010, ..., 0.013}
  EXPECT_NEAR(s.max_lateral_velocity, 0.20, 1e-12);
  EXPECT_NEAR(s.max_forward_velocity, 0.01, 1e-12);
  EXPECT_NEAR(s.cadence, 1.0 / 0.37, 1e-9);
}

}  // namespace
}  // namespace pab::control
