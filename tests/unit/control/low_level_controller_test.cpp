// Low-level servo (paper Sec. III-C) against hand computations with the Meka
// SEA figures of the facts file.
#include "control/low_level_controller.hpp"

#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

constexpr double kN = 102.92, kKt = 0.217, kEta = 0.85, kLimit = 3.0;

JointServoParams zeroGains() {
  JointServoParams p;
  p.gains.kp = 0.0;
  p.gains.kd = 0.0;
  return p;
}

TEST(LowLevelController, DefaultsAreTheMekaFigures) {
  const ActuatorParams a;
  EXPECT_EQ(a.gear_ratio, kN);
  EXPECT_EQ(a.torque_constant, kKt);
  EXPECT_EQ(a.efficiency, kEta);
  EXPECT_EQ(a.current_limit, kLimit);
}

TEST(LowLevelController, JointAngleIsMotorAngleOverRatio) {
  const ActuatorParams a;
  EXPECT_DOUBLE_EQ(jointFromMotor(a, 51.46), 0.5);  // 51.46 / 102.92
  const ServoOutput out = servoTick(zeroGains(), {0.0, 0.0, 0.0, -10.292, 20.584});
  EXPECT_DOUBLE_EQ(out.joint_pos, -0.1);
  EXPECT_DOUBLE_EQ(out.joint_vel, 0.2);
}

TEST(LowLevelController, FeedForwardCurrentUntilClipped) {
  const JointServoParams p = zeroGains();
  // Torque at the current limit: 3 * 102.92 * 0.217 * 0.85 = 56.950782 N m.
  const double tau_at_limit = kLimit * kN * kKt * kEta;
  EXPECT_NEAR(tau_at_limit, 56.950782, 1e-6);
  for (double tau : {-56.0, -20.0, -1.0, 0.0, 0.5, 13.7, 56.9}) {
    const ServoOutput out = servoTick(p, {0.0, 0.0, tau, 0.0, 0.0});
    EXPECT_NEAR(out.current, tau / (kN * kKt * kEta), 1e-15) << tau;
    EXPECT_FALSE(out.saturated) << tau;
  }
  for (double tau : {57.0, 100.0, 1e6}) {
    EXPECT_EQ(servoTick(p, {0.0, 0.0, tau, 0.0, 0.0}).current, kLimit);
    EXPECT_EQ(servoTick(p, {0.0, 0.0, -tau, 0.0, 0.0}).current, -kLimit);
    EXPECT_TRUE(servoTick(p, {0.0, 0.0, tau, 0.0, 0.0}).saturated);
  }
}

TEST(LowLevelController, PdSignAndUnitsByHand) {
  JointServoParams p;
  p.gains.kp = 300.0;
  p.gains.kd = 10.0;
  // Joint at motor/N = 0.3 rad moving at 0.5 rad/s; desired 0.31 rad at 0 rad/s.
  const double motor_pos = 0.3 * kN, motor_vel = 0.5 * kN;
  const ServoOutput out = servoTick(p, {0.31, 0.0, 2.0, motor_pos, motor_vel});
  // tau_pd = 300 * 0.01 + 10 * (0 - 0.5) = 3 - 5 = -2 N m: the damping wins,
  // the torque opposes the motion. With 2 N m feed-forward the total is 0.
  EXPECT_NEAR(out.tau_pd, -2.0, 1e-12);
  EXPECT_NEAR(out.current, 0.0, 1e-12);
  // Behind the target and at rest: positive torque, current = 3 N m / (N kt eta).
  const ServoOutput push = servoTick(p, {0.31, 0.0, 0.0, motor_pos, 0.0});
  EXPECT_NEAR(push.tau_pd, 3.0, 1e-12);
  EXPECT_NEAR(push.current, 3.0 / (kN * kKt * kEta), 1e-15);
  EXPECT_GT(push.current, 0.0);
}

TEST(LowLevelController, VectorUpdateMatchesPerJointAndDoesNotAllocate) {
  std::vector<JointServoParams> joints(6);
  joints[2].gains.kp = 150.0;
  joints[2].gains.kd = 4.0;
  joints[4].actuator.current_limit = 1.0;
  LowLevelController llc(joints);
  Eigen::VectorXd q_des(6), qdot_des(6), tau(6), mpos(6), mvel(6), current(6);
  q_des << 0.1, -0.2, 0.3, 0.0, 1.0, -1.0;
  qdot_des << 0.0, 0.1, -0.1, 0.2, 0.0, 0.0;
  tau << 1.0, -2.0, 30.0, 0.0, 10.0, -5.0;
  mpos = 0.9 * kN * q_des;
  mvel.setConstant(0.05 * kN);
  test::AllocationCounter counter;
  const int clipped = llc.update(q_des, qdot_des, tau, mpos, mvel, current);
  EXPECT_EQ(counter.count(), 0);
  for (int i = 0; i < 6; ++i) {
    const ServoOutput ref = servoTick(joints[static_cast<std::size_t>(i)], {q_des[i], qdot_des[i], tau[i], mpos[i], mvel[i]});
    EXPECT_EQ(current[i], ref.current) << i;
  }
  EXPECT_EQ(clipped, 1);  // joint 4: 10 N m + PD exceeds its 1 A limit
  EXPECT_EQ(current[4], 1.0);
}

// The counter must see both kinds of heap use, or the no-allocation tests prove nothing.
TEST(AllocationCounter, SeesEigenAndOperatorNew) {
  test::AllocationCounter counter;
  Eigen::VectorXd v(32);
  v.setZero();
  EXPECT_GE(counter.count(), 1);
  counter.reset();
  auto* p = new int(3);
  EXPECT_EQ(counter.count(), 1);
  delete p;
}

TEST(LowLevelController, RejectsNonPhysicalFigures) {
  std::vector<JointServoParams> joints(1);
  joints[0].actuator.efficiency = 1.2;
  EXPECT_THROW(LowLevelController{joints}, std::invalid_argument);
}

}  // namespace
}  // namespace pab::control
