// Safety layer: limit clipping, the NaN/inf damping latch, and the QP failure
// fallback, with Mercury's limits from the facts file.
#include "control/safety.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class SafetyTest : public ::testing::Test {
 protected:
  SafetyTest() : safety(mercuryJointLimits(), params()) {
    q_des << 0.1, -0.3, 0.8, -0.1, -0.3, 0.8;
    qdot_des << 0.1, 0.2, -0.3, 0.0, 0.1, 0.0;
    tau << 5.0, -20.0, 40.0, -5.0, -20.0, 40.0;
    q_meas << 0.09, -0.31, 0.82, -0.1, -0.29, 0.79;
    qdot_meas << 1.0, -2.0, 0.5, 0.0, 3.0, -1.0;
  }
  static SafetyParams params() {
    SafetyParams p;
    p.damping = 4.0;
    p.max_consecutive_qp_failures = 5;
    return p;
  }
  const CheckedJointCommand& tick(bool solved = true) { return safety.filter(q_des, qdot_des, tau, solved, q_meas, qdot_meas); }

  SafetyLayer safety;
  Vec6 q_des, qdot_des, tau, q_meas, qdot_meas;
};

TEST_F(SafetyTest, InsideTheLimitsTheCommandPassesUnchanged) {
  const CheckedJointCommand& c = tick();
  EXPECT_EQ(c.q(), Eigen::VectorXd(q_des));
  EXPECT_EQ(c.qdot(), Eigen::VectorXd(qdot_des));
  EXPECT_EQ(c.tau(), Eigen::VectorXd(tau));
  EXPECT_EQ(safety.report().mode, SafetyMode::Normal);
}

TEST_F(SafetyTest, PositionAndTorqueLimitsClip) {
  q_des << 0.4, -1.6, -0.2, -0.3, 1.55, 2.5;
  qdot_des << 1.0, -1.0, -1.0, 1.0, -1.0, 1.0;  // joints 0-2, 5 push outward; 3 inward; 4 inward
  tau << 151.0, -120.0, -250.0, -150.0, 100.0, 101.0;
  const CheckedJointCommand& c = tick();
  Vec6 q_exp, qd_exp, tau_exp;
  q_exp << 0.27, -1.5, 0.0, -0.27, 1.5, 2.0;
  qd_exp << 0.0, 0.0, 0.0, 1.0, -1.0, 0.0;
  tau_exp << 150.0, -100.0, -200.0, -150.0, 100.0, 100.0;
  EXPECT_EQ(c.q(), Eigen::VectorXd(q_exp));
  EXPECT_EQ(c.qdot(), Eigen::VectorXd(qd_exp));
  EXPECT_EQ(c.tau(), Eigen::VectorXd(tau_exp));
  EXPECT_EQ(safety.report().position_clips, 6);
  EXPECT_EQ(safety.report().torque_clips, 4);  // -150 and 100 are on the limit, not beyond
}

TEST_F(SafetyTest, NonFiniteCommandLatchesDampingAndHolds) {
  tick();
  qdot_des[2] = kNaN;
  const CheckedJointCommand& c = tick();
  EXPECT_TRUE(safety.latched());
  EXPECT_EQ(safety.report().latch_reason, LatchReason::NonFiniteCommand);
  EXPECT_EQ(safety.report().mode, SafetyMode::Damping);
  // Damping mode: position target = measured (no stiffness), zero velocity,
  // tau = -4 * qdot_measured.
  EXPECT_EQ(c.q(), Eigen::VectorXd(q_meas));
  EXPECT_TRUE(c.qdot().isZero(0.0));
  EXPECT_EQ(c.tau(), Eigen::VectorXd(-4.0 * qdot_meas));
  // A clean command does not unlatch it.
  qdot_des[2] = 0.0;
  for (int k = 0; k < 10; ++k) tick();
  EXPECT_TRUE(safety.latched());
  EXPECT_EQ(safety.command().tau(), Eigen::VectorXd(-4.0 * qdot_meas));
  safety.reset();
  EXPECT_FALSE(safety.latched());
  EXPECT_EQ(tick().tau(), Eigen::VectorXd(tau));
}

TEST_F(SafetyTest, InfiniteTorqueFromASolvedQpLatches) {
  tau[4] = kInf;
  tick(true);
  EXPECT_EQ(safety.report().latch_reason, LatchReason::NonFiniteTorque);
}

TEST_F(SafetyTest, DampingModeSurvivesBrokenMeasurements) {
  tick();
  q_meas[1] = kNaN;
  qdot_meas[3] = kNaN;
  q_des[0] = kNaN;
  const CheckedJointCommand& c = tick();
  EXPECT_TRUE(c.q().allFinite());
  EXPECT_TRUE(c.tau().allFinite());
  EXPECT_EQ(c.q()[1], -0.3);  // the last checked target
  EXPECT_EQ(c.tau()[3], 0.0);
}

TEST_F(SafetyTest, QpFailureUsesTheLastGoodTorqueAndCounts) {
  tick(true);
  const Vec6 good = tau;
  tau.setConstant(kNaN);  // whatever a failed QP left behind is never read
  for (int k = 1; k <= 4; ++k) {
    const CheckedJointCommand& c = tick(false);
    EXPECT_EQ(c.tau(), Eigen::VectorXd(good)) << k;
    EXPECT_EQ(c.q(), Eigen::VectorXd(q_des)) << k;
    EXPECT_EQ(safety.report().mode, SafetyMode::QpFallback);
    EXPECT_EQ(safety.report().qp_failures, k);
    EXPECT_EQ(safety.report().consecutive_qp_failures, k);
  }
  EXPECT_FALSE(safety.latched());
  tau = good * 0.5;
  EXPECT_EQ(tick(true).tau(), Eigen::VectorXd(good * 0.5));
  EXPECT_EQ(safety.report().consecutive_qp_failures, 0);
  EXPECT_EQ(safety.report().qp_failures, 4);
  // Five in a row (max_consecutive_qp_failures) latch damping.
  for (int k = 0; k < 5; ++k) tick(false);
  EXPECT_EQ(safety.report().latch_reason, LatchReason::RepeatedQpFailure);
  EXPECT_EQ(safety.report().qp_failures, 9);
}

TEST_F(SafetyTest, FailureBeforeAnyGoodTorqueGivesZeroTorque) {
  const CheckedJointCommand& c = tick(false);
  EXPECT_FALSE(safety.report().has_good_torque);
  EXPECT_TRUE(c.tau().isZero(0.0));
}

TEST_F(SafetyTest, FilterDoesNotAllocate) {
  test::AllocationCounter counter;
  tick(true);
  tick(false);
  q_des[0] = 3.0;
  tick(true);
  q_des[0] = kNaN;
  tick(true);
  EXPECT_EQ(counter.count(), 0);
}

TEST(Safety, RejectsInconsistentLimits) {
  JointLimits l = mercuryJointLimits();
  l.torque_min[2] = 300.0;
  EXPECT_THROW(SafetyLayer{l}, std::invalid_argument);
  l = mercuryJointLimits();
  l.position_max.resize(5);
  EXPECT_THROW(SafetyLayer{l}, std::invalid_argument);
}

}  // namespace
}  // namespace pab::control
