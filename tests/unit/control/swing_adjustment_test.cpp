// Eq. 31 swing adjustment: the abduction and hip targets move by exactly
// K_phi * roll and K_psi * pitch of the body's orientation error, nothing else
// moves, and the switch turns it off. The tilt is checked against rotations
// built from known angles, and against the quaternion components the release
// used (half the angle).
#include "control/swing_adjustment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "control/swing_trajectory.hpp"
#include "control/walking_controller_params.hpp"
#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

Eigen::Matrix3d rotation(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(SwingAdjustment, TiltOfKnownRotations) {
  const BodyTilt roll = bodyTiltError(rotation(0, 0, 0.04), Eigen::Matrix3d::Identity());
  EXPECT_NEAR(roll.roll, 0.04, 1e-15);
  EXPECT_NEAR(roll.pitch, 0.0, 1e-15);
  const BodyTilt pitch = bodyTiltError(rotation(0, -0.03, 0), Eigen::Matrix3d::Identity());
  EXPECT_NEAR(pitch.pitch, -0.03, 1e-15);
  EXPECT_NEAR(pitch.roll, 0.0, 1e-15);
  // Relative to a tilted target: only the difference counts.
  const BodyTilt rel = bodyTiltError(rotation(0, 0, 0.05), rotation(0, 0, 0.02));
  EXPECT_NEAR(rel.roll, 0.03, 1e-15);
  // The release's quaternion x is sin(roll / 2): half the angle.
  const Eigen::Quaterniond q(rotation(0, 0, 0.04));
  EXPECT_NEAR(roll.roll / q.x(), 2.0, 1e-3);
  // Turned to a heading (the walking controller's target): a roll about the
  // heading's x stays roll, whatever the yaw (its abduction axis turned too).
  for (double yaw : {0.5, -1.2, 3.0}) {
    const BodyTilt turned = bodyTiltError(rotation(yaw, 0.0, 0.04), rotation(yaw, 0, 0));
    EXPECT_NEAR(turned.roll, 0.04, 1e-15) << yaw;
    EXPECT_NEAR(turned.pitch, 0.0, 1e-15) << yaw;
    const BodyTilt pitched = bodyTiltError(rotation(yaw, -0.03, 0.0), rotation(yaw, 0, 0));
    EXPECT_NEAR(pitched.pitch, -0.03, 1e-15) << yaw;
    EXPECT_NEAR(pitched.roll, 0.0, 1e-15) << yaw;
  }
}

// The gains per radian: the facts' -2.0 / -3.0 on the release's quaternion
// components (sin(angle / 2)) are, to first order, -1.0 / -1.5 on the angle;
// Mercury runs -1.0 / -1.0 (its pitch gain the pure kinematic compensation,
// walking_controller_params.cpp).
TEST(SwingAdjustment, GainsPerRadianAreTheReleasesQuaternionGainsHalved) {
  const double tilt = 0.03;  // rad
  const double quaternion_part = std::sin(tilt / 2);
  const SwingAdjustmentParams defaults;
  EXPECT_NEAR(defaults.k_roll * tilt, -2.0 * quaternion_part, 1e-5);
  EXPECT_NEAR(defaults.k_pitch * tilt, -3.0 * quaternion_part, 1e-5);
  const SwingAdjustmentParams mercury = mercuryWalkingControllerParams().swing_adjustment;
  EXPECT_EQ(mercury.k_roll, -1.0);
  EXPECT_EQ(mercury.k_pitch, -1.0);
}

TEST(SwingAdjustment, MovesAbductionAndHipByExactlyTheGainTimesTheTilt) {
  SwingJointTrajectory traj(3);
  traj.plan(Eigen::Vector3d(0.05, -0.4, 0.6), Eigen::Vector3d(0.02, -0.75, 1.4), Eigen::Vector3d(-0.04, -0.1, 0.45),
            0.33);
  Eigen::VectorXd s(3), sd(3), sdd(3);
  traj.evaluate(0.25, s, sd, sdd);
  SwingAdjustmentParams params;
  params.k_roll = -2.0;
  params.k_pitch = -3.0;
  const BodyTilt tilt{0.021, -0.013};
  Eigen::VectorXd q = s;
  applySwingAdjustment(params, tilt, /*abduction=*/0, /*hip=*/1, q);
  EXPECT_DOUBLE_EQ(q[0] - s[0], -2.0 * 0.021);
  EXPECT_DOUBLE_EQ(q[1] - s[1], -3.0 * -0.013);
  EXPECT_EQ(q[2], s[2]);  // knee untouched
  // Switched off: no change at all.
  SwingAdjustmentParams off = params;
  off.enabled = false;
  Eigen::VectorXd q_off = s;
  applySwingAdjustment(off, tilt, 0, 1, q_off);
  EXPECT_EQ(q_off, s);
  // Indices into the full actuated vector (left leg of Mercury: 3, 4).
  Eigen::VectorXd all = Eigen::VectorXd::Zero(6);
  applySwingAdjustment(params, tilt, 3, 4, all);
  EXPECT_DOUBLE_EQ(all[3], -0.042);
  EXPECT_DOUBLE_EQ(all[4], 0.039);
  EXPECT_EQ(all.head<3>(), Eigen::Vector3d::Zero());  // the other leg
  EXPECT_EQ(all[5], 0.0);                             // this leg's knee
}

TEST(SwingAdjustment, DoesNotAllocate) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  const Eigen::Matrix3d R = rotation(0.1, 0.02, -0.01);
  test::AllocationCounter counter;
  const BodyTilt t = bodyTiltError(R, Eigen::Matrix3d::Identity());
  applySwingAdjustment({}, t, 0, 1, q);
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace pab::control
