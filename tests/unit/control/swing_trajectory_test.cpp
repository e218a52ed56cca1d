// Swing-leg joint spline: boundary conditions of the paper's half-cosine
// halves, continuity of position and velocity at re-planning, and q/qdot/qddot
// consistency by central finite differences.
#include "control/swing_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

struct Sample {
  Eigen::VectorXd q, qd, qdd;
  explicit Sample(int n) : q(n), qd(n), qdd(n) {}
};

Sample at(const SwingJointTrajectory& s, double t) {
  Sample out(s.jointCount());
  s.evaluate(t, out.q, out.qd, out.qdd);
  return out;
}

class SwingTrajectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ini << 0.05, -0.40, 0.60;
    mid << 0.02, -0.75, 1.40;
    end << -0.04, -0.10, 0.45;
    traj.plan(ini, mid, end, T);
  }
  static constexpr double T = 0.33;
  Eigen::Vector3d ini, mid, end;
  SwingJointTrajectory traj{3};
};

TEST_F(SwingTrajectoryTest, BoundaryConditionsOfTheNominalPlan) {
  const Sample s0 = at(traj, 0.0), sm = at(traj, T / 2), s1 = at(traj, T);
  EXPECT_LT((s0.q - ini).norm(), 1e-15);
  EXPECT_LT((sm.q - mid).norm(), 1e-14);
  EXPECT_LT((s1.q - end).norm(), 1e-15);
  EXPECT_LT(s0.qd.norm(), 1e-15);
  EXPECT_LT(sm.qd.norm(), 1e-12);
  EXPECT_LT(s1.qd.norm(), 1e-15);
  // The paper's formula, evaluated independently inside each half.
  for (double t : {0.03, 0.1, 0.16, 0.2, 0.29}) {
    const bool first = t < T / 2;
    const Eigen::Vector3d a = first ? ini : mid, b = first ? mid : end;
    const double tau = first ? t : t - T / 2;
    const Eigen::Vector3d expected = a + (b - a) * 0.5 * (1.0 - std::cos(std::numbers::pi * tau / (T / 2)));
    EXPECT_LT((at(traj, t).q - expected).norm(), 1e-14) << t;
  }
}

// Central differences of q give qdot, of qdot give qddot.
void expectDerivativesConsistent(const SwingJointTrajectory& traj, double t) {
  const double h = 1e-6;
  const Sample m = at(traj, t - h), c = at(traj, t), p = at(traj, t + h);
  EXPECT_LT(((p.q - m.q) / (2 * h) - c.qd).norm(), 1e-6 * (1 + c.qd.norm())) << t;
  EXPECT_LT(((p.qd - m.qd) / (2 * h) - c.qdd).norm(), 1e-4 * (1 + c.qdd.norm())) << t;
}

TEST_F(SwingTrajectoryTest, FiniteDifferencesGiveVelocityAndAcceleration) {
  for (double t = 0.01; t < T; t += 0.017) {
    if (std::abs(t - T / 2) > 1e-3) expectDerivativesConsistent(traj, t);
  }
}

TEST_F(SwingTrajectoryTest, ReplanAfterMidIsContinuousInPositionAndVelocity) {
  const double tr = 0.21;  // planner late: the joints are moving (qdot != 0)
  const Sample before = at(traj, tr);
  ASSERT_GT(before.qd.norm(), 0.5);
  const Sample earlier = at(traj, 0.1);
  const Eigen::Vector3d new_end(0.10, 0.05, 0.30);
  ASSERT_TRUE(traj.replan(tr, new_end));
  EXPECT_EQ(at(traj, 0.1).q, earlier.q);  // the past is unchanged
  const double h = 1e-9;
  const Sample left = at(traj, tr - h), right = at(traj, tr + h), here = at(traj, tr);
  EXPECT_LT((here.q - before.q).norm(), 1e-14);
  EXPECT_LT((here.qd - before.qd).norm(), 1e-12);
  // Across the re-plan instant q moves by 2 h qdot and qdot barely changes.
  EXPECT_LT((right.q - left.q - 2 * h * here.qd).norm(), 1e-13);
  EXPECT_LT((right.qd - left.qd).norm(), 1e-6);
  // Ends at the new target at rest.
  const Sample last = at(traj, T);
  EXPECT_LT((last.q - new_end).norm(), 1e-14);
  EXPECT_LT(at(traj, T - 1e-9).qd.norm(), 1e-6);
  EXPECT_LT((traj.finalConfiguration() - new_end).norm(), 0.0 + 1e-15);
  for (double t = tr + 0.005; t < T; t += 0.013) expectDerivativesConsistent(traj, t);
}

TEST_F(SwingTrajectoryTest, ReplanExactlyAtMidIsThePaperHalfCosine) {
  const Eigen::Vector3d new_end(0.0, -0.2, 0.5);
  ASSERT_TRUE(traj.replan(T / 2, new_end));
  for (double t : {0.2, 0.25, 0.3}) {
    const double tau = (t - T / 2) / (T / 2);
    const Eigen::Vector3d expected = mid + (new_end - mid) * 0.5 * (1.0 - std::cos(std::numbers::pi * tau));
    EXPECT_LT((at(traj, t).q - expected).norm(), 1e-13) << t;
  }
}

TEST_F(SwingTrajectoryTest, ReplanBeforeMidKeepsTheMidConfiguration) {
  const Eigen::Vector3d new_end(0.0, -0.2, 0.5);
  ASSERT_TRUE(traj.replan(0.1, new_end));
  EXPECT_LT((at(traj, T / 2).q - mid).norm(), 1e-14);
  EXPECT_LT((at(traj, T).q - new_end).norm(), 1e-15);
}

TEST_F(SwingTrajectoryTest, RepeatedReplansStayContinuous) {
  double t = 0.17;
  for (int k = 0; k < 12; ++k, t += 0.012) {  // more re-plans than slots
    const Sample before = at(traj, t);
    const Eigen::Vector3d target = end + Eigen::Vector3d::Constant(0.01 * (k % 3) - 0.01);
    ASSERT_TRUE(traj.replan(t, target));
    const Sample after = at(traj, t);
    EXPECT_LT((after.q - before.q).norm(), 1e-13) << k;
    EXPECT_LT((after.qd - before.qd).norm(), 1e-11) << k;
    EXPECT_LT((at(traj, T).q - target).norm(), 1e-15) << k;
  }
  EXPECT_FALSE(traj.replan(T, end));  // no time left
}

TEST_F(SwingTrajectoryTest, EvaluateAndReplanDoNotAllocate) {
  Eigen::VectorXd q(3), qd(3), qdd(3);
  const Eigen::Vector3d target(0.0, -0.2, 0.5);
  test::AllocationCounter counter;
  traj.evaluate(0.1, q, qd, qdd);
  traj.replan(0.2, target);
  traj.evaluate(0.25, q, qd, qdd);
  traj.plan(ini, mid, end, T);
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace pab::control
