// Vertical-posture swing-leg IK on Mercury: every landing target inside the
// planner's step limits is reached to the facts' 1e-6 m tolerance within the
// joint limits, checked by an independent forward-kinematics evaluation with
// the base upright; and the default landing / retract targets.
#include "control/leg_ik.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>
#include <random>
#include <sstream>

#include "control/swing_targets.hpp"
#include "model/configuration.hpp"
#include "model/kinematics.hpp"
#include "model/urdf_loader.hpp"
#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

const model::Model& mercury() {
  static const model::Model m = model::loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf");
  return m;
}

// Bent-knee standing joints: the IK's starting guess, as the swing start is.
Eigen::VectorXd standingJoints(const model::Model& m) {
  Eigen::VectorXd j = Eigen::VectorXd::Zero(m.nj);
  for (const char* side : {"r_", "l_"}) {
    j[m.jointIndex(std::string(side) + "hip")] = -0.3;
    j[m.jointIndex(std::string(side) + "knee")] = 0.6;
  }
  return j;
}

// Foot position for the base at p rotated by R, the leg's joints set.
Eigen::Vector3d footUnder(const model::Model& m, const ResolvedLeg& leg, const Eigen::Vector3d& p,
                          const Eigen::Matrix3d& R, Eigen::VectorXd joints, const Eigen::VectorXd& leg_joints) {
  for (std::size_t k = 0; k < leg.joints.size(); ++k) joints[leg.joints[k]] = leg_joints[static_cast<Eigen::Index>(k)];
  Eigen::VectorXd q(m.nq);
  const Eigen::Quaterniond r(R);
  q << p, r.w(), r.x(), r.y(), r.z(), joints;
  model::Data data(m);
  model::forwardKinematics(m, data, q);
  return footPosition(data, leg);
}

// Foot position for the upright base at p (yaw) with the leg's joints set.
Eigen::Vector3d footAt(const model::Model& m, const ResolvedLeg& leg, const Eigen::Vector3d& p, double yaw,
                       const Eigen::VectorXd& joints, const Eigen::VectorXd& leg_joints) {
  return footUnder(m, leg, p, Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(), joints,
                   leg_joints);
}

// Planner step limits relative to the stance foot [facts]: x in [-0.35, 0.35],
// |y| in [0.08, 0.45] towards the swing side. The base is at 0.89 m, half way
// between the stance foot and the target (where the LIP base is at the switch).
TEST(LegIk, ReachesEveryLandingTargetInsideTheStepLimits) {
  const model::Model& m = mercury();
  LegIk ik(m, mercuryBiped());
  const ResolvedBiped biped = resolve(m, mercuryBiped());
  const Eigen::VectorXd guess = standingJoints(m);
  Eigen::VectorXd leg(3);
  int solved = 0, worst_iterations = 0;
  double worst_error = 0.0;
  for (Side swing : kSides) {
    const double sign = swing == Side::Left ? 1.0 : -1.0;
    const Eigen::Vector3d stance_foot(0.2, -sign * 0.13, 0.0);
    for (int ix = 0; ix <= 14; ++ix) {
      for (int iy = 0; iy <= 10; ++iy) {
        const double x = -0.35 + 0.05 * ix, y = 0.08 + 0.037 * iy;
        const Eigen::Vector3d target = stance_foot + Eigen::Vector3d(x, sign * y, 0.0);
        Eigen::Vector3d base = 0.5 * (stance_foot + target);
        base.z() = 0.89;
        const LegIkResult r = ik.solve(swing, base, 0.0, target, guess, leg);
        ASSERT_TRUE(r.converged) << "x " << x << " y " << y;
        EXPECT_TRUE(r.within_limits) << "x " << x << " y " << y << " q " << leg.transpose();
        const double error = (footAt(m, biped.leg(swing), base, 0.0, guess, leg) - target).norm();
        EXPECT_LE(error, 1e-6) << "x " << x << " y " << y;
        worst_error = std::max(worst_error, error);
        worst_iterations = std::max(worst_iterations, r.iterations);
        ++solved;
      }
    }
  }
  EXPECT_EQ(solved, 2 * 15 * 11);
  EXPECT_LE(worst_iterations, 20);
  std::ostringstream worst;
  worst << std::scientific << worst_error;
  RecordProperty("worst_error_m", worst.str());
  RecordProperty("worst_newton_iterations", worst_iterations);
}

TEST(LegIk, RetractTargetWithYawAndTheOtherLegUntouched) {
  const model::Model& m = mercury();
  LegIk ik(m, mercuryBiped());
  const ResolvedBiped biped = resolve(m, mercuryBiped());
  const SwingTargetParams targets;
  const double yaw = 0.3;
  const Eigen::Vector3d base(0.4, 0.1, 0.89);
  const Eigen::Vector3d foot_start = defaultLandingLocation(targets, Side::Right, base, yaw, 0.0) +
                                     Eigen::Vector3d(-0.1, 0.02, 0.0);
  const Eigen::Vector3d retract = retractLocation(targets, Side::Right, foot_start, base, yaw, 0.0);
  EXPECT_NEAR(retract.z(), 0.1, 1e-15);
  Eigen::VectorXd guess = standingJoints(m), leg(3);
  guess[m.jointIndex("l_knee")] = 0.9;
  const LegIkResult r = ik.solve(Side::Right, base, yaw, retract, guess, leg);
  ASSERT_TRUE(r.converged);
  EXPECT_TRUE(r.within_limits);
  EXPECT_LE((footAt(m, biped.leg(Side::Right), base, yaw, guess, leg) - retract).norm(), 1e-6);
  // Unreachable (below the ground by a leg length): reported, not converged.
  const LegIkResult far = ik.solve(Side::Right, base, yaw, Eigen::Vector3d(0.4, 0.0, -1.0), guess, leg);
  EXPECT_FALSE(far.converged);
  EXPECT_GT(far.error, 0.5);
}

TEST(SwingTargets, DefaultLandingAndRetractByHand) {
  const SwingTargetParams p;
  const Eigen::Vector3d base(1.0, 2.0, 0.89);
  // No yaw: (-0.07, +-0.13) from the base, on the ground.
  EXPECT_LT((defaultLandingLocation(p, Side::Left, base, 0.0, 0.0) - Eigen::Vector3d(0.93, 2.13, 0.0)).norm(), 1e-15);
  EXPECT_LT((defaultLandingLocation(p, Side::Right, base, 0.0, 0.02) - Eigen::Vector3d(0.93, 1.87, 0.02)).norm(), 1e-15);
  // Yaw 90 deg: the offset turns with the heading, (-0.07, 0.13) -> (-0.13, -0.07).
  EXPECT_LT((defaultLandingLocation(p, Side::Left, base, std::numbers::pi / 2, 0.0) - Eigen::Vector3d(0.87, 1.93, 0.0)).norm(), 1e-15);
  // Retract: x-y midpoint of start (1.1, 2.3) and the default (0.93, 2.13), 0.1 m up.
  const Eigen::Vector3d r = retractLocation(p, Side::Left, Eigen::Vector3d(1.1, 2.3, 0.0), base, 0.0, 0.0);
  EXPECT_LT((r - Eigen::Vector3d(1.015, 2.215, 0.1)).norm(), 1e-15);
}

// Under a tilted base the re-solved leg puts the foot where the original
// joints put it with the base upright (forward kinematics of both, 1e-6 m),
// over random swing configurations and tilts up to 0.1 rad of roll and pitch.
TEST(LegIk, HoldFootUnderTiltKeepsTheUprightFootPosition) {
  const model::Model& m = mercury();
  LegIk ik(m, mercuryBiped());
  const ResolvedBiped biped = resolve(m, mercuryBiped());
  const Eigen::VectorXd guess = standingJoints(m);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> tilt(-0.1, 0.1), joint(-0.2, 0.2);
  Eigen::VectorXd upright(3), tilted(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Side side = trial % 2 ? Side::Left : Side::Right;
    const ResolvedLeg& leg = biped.leg(side);
    for (Eigen::Index k = 0; k < 3; ++k) upright[k] = guess[leg.joints[static_cast<std::size_t>(k)]] + joint(rng);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY())).toRotationMatrix();
    tilted = upright;
    const LegIkResult r = ik.holdFootUnderTilt(side, R, guess, tilted);
    ASSERT_TRUE(r.converged) << "trial " << trial;
    const Eigen::Vector3d want = footUnder(m, leg, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), guess, upright);
    EXPECT_LT((footUnder(m, leg, Eigen::Vector3d::Zero(), R, guess, tilted) - want).norm(), 1e-6) << "trial " << trial;
    EXPECT_GT((footUnder(m, leg, Eigen::Vector3d::Zero(), R, guess, upright) - want).norm(), 1e-3) << "the tilt moved the foot";
  }
}

// For a small roll the abduction change is -roll to first order, Eq. 31's
// K_phi = -1 per radian (the release's -2.0 on sin(roll / 2); robots/mercury);
// the rest of the change is the height
// the swing hip lost, which Eq. 31 leaves uncorrected.
TEST(LegIk, HoldFootUnderTiltMatchesEq31ToFirstOrderInTheAbduction) {
  const model::Model& m = mercury();
  LegIk ik(m, mercuryBiped());
  const ResolvedBiped biped = resolve(m, mercuryBiped());
  const Eigen::VectorXd guess = standingJoints(m);
  const double roll = 1e-4;
  for (Side side : kSides) {
    const ResolvedLeg& leg = biped.leg(side);
    Eigen::VectorXd upright(3), tilted(3);
    for (Eigen::Index k = 0; k < 3; ++k) upright[k] = guess[leg.joints[static_cast<std::size_t>(k)]];
    tilted = upright;
    ik.holdFootUnderTilt(side, Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix(), guess, tilted);
    EXPECT_NEAR((tilted[0] - upright[0]) / roll, -1.0, 0.02) << (side == Side::Left ? "left" : "right");
  }
}

TEST(LegIk, HoldFootUnderTiltDoesNotAllocate) {
  const model::Model& m = mercury();
  LegIk ik(m, mercuryBiped());
  const Eigen::VectorXd guess = standingJoints(m);
  Eigen::VectorXd leg = Eigen::Vector3d(0.1, -0.3, 0.6);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
  test::AllocationCounter counter;
  const LegIkResult r = ik.holdFootUnderTilt(Side::Left, R, guess, leg);
  const long count = counter.count();
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(count, 0);
}

TEST(LegIk, SolveDoesNotAllocate) {
  const model::Model& m = mercury();
  LegIk ik(m, mercuryBiped());
  const Eigen::VectorXd guess = standingJoints(m);
  Eigen::VectorXd leg(3);
  const Eigen::Vector3d base(0.0, 0.0, 0.89), target(0.1, 0.2, 0.05);
  test::AllocationCounter counter;
  const LegIkResult r = ik.solve(Side::Left, base, 0.0, target, guess, leg);
  const long count = counter.count();
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(count, 0);
}

}  // namespace
}  // namespace pab::control
