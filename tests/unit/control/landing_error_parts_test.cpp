// The landing error's split by cause on Mercury, each part checked against
// the rigid-body geometry it stands for, computed without the decomposition:
// a base displaced from the IK's base moves the foot by the displacement; a
// base rolled about its origin swings the foot about that origin; Eq. 31's
// abduction counter-roll leaves only the abduction joint's own displacement;
// the parts always add up to planned - estimated foot; and compute() does not
// allocate.
#include "control/landing_error_parts.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "control/leg_ik.hpp"
#include "control/walking_controller_params.hpp"
#include "model/kinematics.hpp"
#include "model/urdf_loader.hpp"
#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

struct Mercury {
  model::Model model = model::loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf");
  BipedDefinition biped = mercuryWalkingControllerParams().biped;
  ResolvedBiped legs = resolve(model, biped);
  const ResolvedLeg& right = legs.leg(Side::Right);
  Eigen::VectorXd joints = Eigen::VectorXd::Zero(model.nj);
  Eigen::Vector3d ik_base{0.1, -0.02, 0.89};      // m, where the IK placed the base
  Eigen::Vector3d target{0.05, -0.19, 0.023};     // m, the landing it solved for
  Eigen::VectorXd final_joints = Eigen::VectorXd::Zero(3);

  Mercury() {
    for (const char* side : {"r_", "l_"}) {
      joints[model.jointIndex(std::string(side) + "hip")] = -0.3;
      joints[model.jointIndex(std::string(side) + "knee")] = 0.6;
    }
    LegIk ik(model, biped);
    EXPECT_TRUE(ik.solve(Side::Right, ik_base, 0.0, target, joints, final_joints).converged);
  }

  // The estimate: the base at p rotated by R, the right leg at `leg`.
  Eigen::VectorXd estimate(const Eigen::Vector3d& p, const Eigen::Matrix3d& R, const Eigen::VectorXd& leg) const {
    Eigen::VectorXd all = joints;
    for (std::size_t k = 0; k < right.joints.size(); ++k) all[right.joints[k]] = leg[static_cast<Eigen::Index>(k)];
    const Eigen::Quaterniond r(R);
    Eigen::VectorXd q(model.nq);
    q << p, r.w(), r.x(), r.y(), r.z(), all;
    return q;
  }
  Eigen::Vector3d foot(const Eigen::VectorXd& q) const {
    model::Data data(model);
    model::forwardKinematics(model, data, q);
    return footPosition(data, right);
  }
};

const Eigen::Vector3d kNone = Eigen::Vector3d::Zero();

TEST(LandingErrorParts, AStepThatWentAsPlannedHasNone) {
  Mercury m;
  LandingErrorDecomposition split(m.model);
  const auto q = m.estimate(m.ik_base, Eigen::Matrix3d::Identity(), m.final_joints);
  const LandingErrorParts parts = split.compute(m.right, q, m.target.head<2>(), m.foot(q).head<2>(), m.final_joints, kNone, m.final_joints);
  EXPECT_LT(parts.base_prediction.norm(), 1e-6);  // the IK's tolerance
  EXPECT_LT(parts.tilt.norm(), 1e-12);
  EXPECT_LT(parts.unfinished_swing.norm(), 1e-12);
  EXPECT_LT(parts.tracking.norm(), 1e-12);
}

TEST(LandingErrorParts, ABaseShortOfThePredictionMovesTheFootByAsMuch) {
  Mercury m;
  LandingErrorDecomposition split(m.model);
  const Eigen::Vector3d offset(-0.012, 0.023, -0.004);  // m, the base short of where the planner said
  const auto q = m.estimate(m.ik_base + offset, Eigen::Matrix3d::Identity(), m.final_joints);
  const LandingErrorParts parts = split.compute(m.right, q, m.target.head<2>(), m.foot(q).head<2>(), m.final_joints, kNone, m.final_joints);
  EXPECT_NEAR(parts.base_prediction.x(), -offset.x(), 1e-6);
  EXPECT_NEAR(parts.base_prediction.y(), -offset.y(), 1e-6);
  EXPECT_LT((parts.tilt + parts.unfinished_swing + parts.tracking).norm(), 1e-12);
}

TEST(LandingErrorParts, ARolledBaseSwingsTheFootAboutItsOrigin) {
  Mercury m;
  LandingErrorDecomposition split(m.model);
  const double roll = 0.044;  // rad, case 2's largest at a touch-down (step 57, seed 1)
  const Eigen::Matrix3d R = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto q = m.estimate(m.ik_base, R, m.final_joints);
  const LandingErrorParts parts = split.compute(m.right, q, m.target.head<2>(), m.foot(q).head<2>(), m.final_joints, kNone, m.final_joints);
  // The upright foot, rotated rigidly about the base origin.
  const Eigen::Vector3d upright = m.foot(m.estimate(m.ik_base, Eigen::Matrix3d::Identity(), m.final_joints));
  const Eigen::Vector3d rolled = m.ik_base + R * (upright - m.ik_base);
  EXPECT_NEAR(parts.tilt.x(), upright.x() - rolled.x(), 1e-12);
  EXPECT_NEAR(parts.tilt.y(), upright.y() - rolled.y(), 1e-12);
  EXPECT_GT(std::abs(parts.tilt.y()), 0.03);  // about the leg's 0.87 m times the roll
  EXPECT_LT(parts.base_prediction.norm(), 1e-6);
}

// Eq. 31 with K_phi = -1: the leg below the abduction joint is upright again,
// so the foot moves only with the abduction joint, (R - I) r_abduction.
TEST(LandingErrorParts, TheAbductionCounterRollLeavesOnlyTheJointsOwnMove) {
  Mercury m;
  LandingErrorDecomposition split(m.model);
  const double roll = 0.044;  // rad
  const Eigen::Matrix3d R = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::VectorXd correction = Eigen::VectorXd::Zero(3);
  correction[0] = -roll;  // abduction is the leg's first joint
  const Eigen::VectorXd corrected = m.final_joints + correction;
  const auto q = m.estimate(m.ik_base, R, corrected);
  const LandingErrorParts parts =
      split.compute(m.right, q, m.target.head<2>(), m.foot(q).head<2>(), m.final_joints, correction, corrected);
  const Eigen::Vector3d r_abduction = m.model.joints[static_cast<std::size_t>(m.model.jointIndex("r_abduction"))]
                                          .placementInParent.translation;
  const Eigen::Vector3d moved = (R - Eigen::Matrix3d::Identity()) * r_abduction;
  EXPECT_NEAR(parts.tilt.x(), -moved.x(), 1e-12);
  EXPECT_NEAR(parts.tilt.y(), -moved.y(), 1e-12);
  EXPECT_LT(std::abs(parts.tilt.y()), 1e-3);
  EXPECT_LT((parts.unfinished_swing + parts.tracking).norm(), 1e-12);
}

// Everything wrong at once: the four parts add up to planned - estimated
// foot, the unfinished swing is the last command's foot short of the final
// joints', and tracking the measured joints' short of the command's.
TEST(LandingErrorParts, ThePartsAddUpToTheEstimatedLandingError) {
  Mercury m;
  LandingErrorDecomposition split(m.model);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(-0.02, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  const Eigen::Vector3d base = m.ik_base + Eigen::Vector3d(0.01, -0.015, -0.003);
  const Eigen::VectorXd correction = Eigen::Vector3d(-0.03, 0.02, 0.0);
  const Eigen::VectorXd commanded = m.final_joints + correction + Eigen::Vector3d(0.04, -0.05, 0.08);
  const Eigen::VectorXd measured = commanded + Eigen::Vector3d(-0.01, 0.015, -0.02);
  const auto q = m.estimate(base, R, measured);
  const LandingErrorParts parts = split.compute(m.right, q, m.target.head<2>(), m.foot(q).head<2>(), m.final_joints, correction, commanded);
  const Eigen::Vector2d foot = m.foot(q).head<2>();
  EXPECT_NEAR((parts.sum() - (m.target.head<2>() - foot)).norm(), 0.0, 1e-12);
  const Eigen::Vector2d at_command = m.foot(m.estimate(base, R, commanded)).head<2>();
  const Eigen::Vector2d at_final = m.foot(m.estimate(base, R, m.final_joints + correction)).head<2>();
  EXPECT_NEAR((parts.tracking - (at_command - foot)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((parts.unfinished_swing - (at_final - at_command)).norm(), 0.0, 1e-12);
  EXPECT_GT(parts.tracking.norm(), 0.005);
  EXPECT_GT(parts.unfinished_swing.norm(), 0.02);
}

TEST(LandingErrorParts, ComputeDoesNotAllocate) {
  Mercury m;
  LandingErrorDecomposition split(m.model);
  const Eigen::VectorXd correction = Eigen::Vector3d(-0.03, 0.02, 0.0);
  const auto q = m.estimate(m.ik_base, Eigen::Matrix3d::Identity(), m.final_joints);
  const Eigen::Vector2d planned = m.target.head<2>(), foot = m.foot(q).head<2>();
  const long before = test::allocationCount();
  const LandingErrorParts parts = split.compute(m.right, q, planned, foot, m.final_joints, correction, m.final_joints);
  EXPECT_EQ(test::allocationCount() - before, 0);
  EXPECT_GT(parts.tilt.norm() + parts.unfinished_swing.norm(), 0.0);
}

}  // namespace
}  // namespace pab::control
