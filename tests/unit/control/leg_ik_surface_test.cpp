// 6-D swing-leg IK for surface feet on Valkyrie and Atlas (facts: "swing-leg IK
// solves the full 6-D foot pose"). The reference is a forward kinematics
// written out here from the URDF numbers (joint origins and axes of the leg,
// all rpy 0), not PAB's model::forwardKinematics: random leg configurations
// inside the joint limits round-trip through their foot pose; level-sole
// targets Rz(yaw) give a world-vertical sole z axis with heading yaw; a target
// out of reach is reported, finite, after max_iterations; solve() does not
// allocate; point feet refuse a rotation target.
#include "control/leg_ik.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "model/urdf_loader.hpp"
#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

// One leg as its URDF writes it: per joint the origin in the parent link
// (rpy 0 throughout) and the axis (0 x, 1 y, 2 z), then the contact frame's
// fixed offset from the last link.
struct LegChain {
  std::array<Eigen::Vector3d, 6> origin;
  std::array<int, 6> axis;
  Eigen::Vector3d contact;
};

struct Pose {
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
};

// Pelvis at `base` with yaw, upright; joints in the leg's order.
Pose chainPose(const LegChain& c, const Eigen::Vector3d& base, double yaw, const Eigen::VectorXd& joints) {
  Pose x{base, Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix()};
  for (std::size_t k = 0; k < 6; ++k) {
    x.p += x.R * c.origin[k];
    x.R = x.R * Eigen::AngleAxisd(joints[static_cast<Eigen::Index>(k)], Eigen::Vector3d::Unit(c.axis[k])).toRotationMatrix();
  }
  x.p += x.R * c.contact;
  return x;
}

double rotationAngle(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A * B.transpose()).angle();
}

struct Robot {
  std::string name;
  std::string urdf;
  BipedDefinition biped;
  std::array<LegChain, 2> chains;  // by Side
  double base_height;              // m, pelvis above the ground [facts]
  double contact_height;           // m, contact frame above the ground on a level sole
  double step_y_max;               // m, planner's lateral step limit [facts]
};

LegDefinition leg(std::vector<std::string> joints, const std::string& foot) {
  LegDefinition l;
  l.joints = std::move(joints);
  l.foot.frame = foot;
  l.foot.type = ContactType::kSurface;
  l.abduction_joint = l.joints[1];
  l.hip_joint = l.joints[2];
  return l;
}

// robots/valkyrie/valkyrie.urdf, joints leftHipYaw..leftAnkleRoll and
// leftCOP_Offset (the right leg mirrors y).
Robot valkyrie() {
  Robot r;
  r.name = "valkyrie";
  r.urdf = PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf";
  r.biped.base_frame = "pelvis";
  for (Side s : kSides) {
    const std::string p = s == Side::Left ? "left" : "right";
    const double y = s == Side::Left ? 1.0 : -1.0;
    r.biped.legs[index(s)] = leg({p + "HipYaw", p + "HipRoll", p + "HipPitch", p + "KneePitch", p + "AnklePitch",
                                  p + "AnkleRoll"},
                                 p + "COP_Frame");
    r.chains[index(s)] = {{Eigen::Vector3d(0.0, y * 0.1016, -0.1853), Eigen::Vector3d(0.0, 0.0, 0.0),
                           Eigen::Vector3d(0.0, 0.0, -0.0609), Eigen::Vector3d(0.000112225, y * 0.0361046, -0.430959),
                           Eigen::Vector3d(-0.0102381, 0.0, -0.40627), Eigen::Vector3d(0.0, 0.0, 0.0)},
                          {2, 0, 1, 1, 1, 0},
                          Eigen::Vector3d(0.0189, 0.0, -0.0783)};
  }
  r.base_height = 1.05;     // [facts]
  r.contact_height = 0.0;   // the COP frame lies on the sole
  r.step_y_max = 0.5;       // [facts]
  return r;
}

// robots/atlas/atlas.urdf, joints l_leg_hpz..l_leg_akx; the contact frame is
// l_foot at the ankle (the URDF has no sole frame).
Robot atlas() {
  Robot r;
  r.name = "atlas";
  r.urdf = PAB_SOURCE_DIR "/robots/atlas/atlas.urdf";
  r.biped.base_frame = "pelvis";
  for (Side s : kSides) {
    const std::string p = s == Side::Left ? "l_leg_" : "r_leg_";
    const double y = s == Side::Left ? 1.0 : -1.0;
    r.biped.legs[index(s)] = leg({p + "hpz", p + "hpx", p + "hpy", p + "kny", p + "aky", p + "akx"},
                                 s == Side::Left ? "l_foot" : "r_foot");
    r.chains[index(s)] = {{Eigen::Vector3d(0.0, y * 0.089, 0.0), Eigen::Vector3d(0.0, 0.0, 0.0),
                           Eigen::Vector3d(0.05, 0.0, -0.05), Eigen::Vector3d(-0.05, 0.0, -0.374),
                           Eigen::Vector3d(0.0, 0.0, -0.422), Eigen::Vector3d(0.0, 0.0, 0.0)},
                          {2, 0, 1, 1, 1, 0},
                          Eigen::Vector3d::Zero()};
  }
  r.base_height = 0.872;     // [facts]
  r.contact_height = 0.0975;  // ankle above the sole (robot-models.md 3.3, soft-feet SDF box)
  r.step_y_max = 0.45;        // [facts]
  return r;
}

const model::Model& modelOf(const Robot& r) {
  static const model::Model valk = model::loadUrdf(valkyrie().urdf);
  static const model::Model atl = model::loadUrdf(atlas().urdf);
  return r.name == "valkyrie" ? valk : atl;
}

std::vector<int> legIndices(const model::Model& m, const Robot& r, Side s) {
  std::vector<int> out;
  for (const std::string& j : r.biped.legs[index(s)].joints) out.push_back(m.jointIndex(j));
  return out;
}

// Bent-knee stance, sole level: the IK's starting guess, as the swing start is.
Eigen::VectorXd standingJoints(const model::Model& m, const Robot& r) {
  Eigen::VectorXd j = Eigen::VectorXd::Zero(m.nj);
  for (Side s : kSides) {
    const std::vector<int> idx = legIndices(m, r, s);
    j[idx[2]] = -0.3;
    j[idx[3]] = 0.6;
    j[idx[4]] = -0.3;
  }
  return j;
}

// Smallest singular value of the 6 x 6 pose Jacobian (central differences of
// chainPose; rows [position; rotation], the IK's rows).
double smallestSingularValue(const LegChain& c, const Eigen::VectorXd& q) {
  const double h = 1e-6;
  Eigen::Matrix<double, 6, 6> J;
  for (Eigen::Index k = 0; k < 6; ++k) {
    Eigen::VectorXd plus = q, minus = q;
    plus[k] += h;
    minus[k] -= h;
    const Pose a = chainPose(c, Eigen::Vector3d::Zero(), 0.0, plus);
    const Pose b = chainPose(c, Eigen::Vector3d::Zero(), 0.0, minus);
    J.block<3, 1>(0, k) = (a.p - b.p) / (2 * h);
    const Eigen::AngleAxisd d(a.R * b.R.transpose());
    J.block<3, 1>(3, k) = d.angle() * d.axis() / (2 * h);
  }
  return Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>>(J).singularValues()[5];
}

Robot robotNamed(const std::string& name) { return name == "valkyrie" ? valkyrie() : atlas(); }

class LegIkSurface : public ::testing::TestWithParam<std::string> {};

// 200 random leg configurations inside the limits (5 % margin each end, the
// knee bent at least 0.2 rad), base upright at a random position and yaw; the
// IK starts 0.1 rad (per joint, uniform) away and must reproduce the pose. A
// well-conditioned leg (smallest singular value >= 0.05) also gets its joints
// back: |dq| <= |pose error| / sigma_min.
TEST_P(LegIkSurface, RandomConfigurationsRoundTrip) {
  const Robot r = robotNamed(GetParam());
  const model::Model& m = modelOf(r);
  LegIk ik(m, r.biped);
  const LegIkParams params;
  std::mt19937 rng(20180);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd guess = standingJoints(m, r), original(6), solved(6);
  int worst_iterations = 0, joints_checked = 0;
  double worst_position = 0.0, worst_rotation = 0.0, worst_joint = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Side side = trial % 2 == 0 ? Side::Left : Side::Right;
    const std::vector<int> idx = legIndices(m, r, side);
    Eigen::VectorXd start = guess;
    for (std::size_t k = 0; k < 6; ++k) {
      const model::Joint& j = m.joints[static_cast<std::size_t>(idx[k])];
      double lo = j.lowerLimit, hi = j.upperLimit;
      const double margin = 0.05 * (hi - lo);
      lo += margin;
      hi -= margin;
      if (k == 3) lo = std::max(lo, 0.2);
      original[static_cast<Eigen::Index>(k)] = lo + (hi - lo) * unit(rng);
      start[idx[k]] = original[static_cast<Eigen::Index>(k)] + 0.2 * (unit(rng) - 0.5);
    }
    const Eigen::Vector3d base(2.0 * unit(rng) - 1.0, 2.0 * unit(rng) - 1.0, r.base_height);
    const double yaw = std::numbers::pi * (2.0 * unit(rng) - 1.0);
    const LegChain& chain = r.chains[index(side)];
    const Pose target = chainPose(chain, base, yaw, original);

    const LegIkResult res = ik.solve(side, base, yaw, target.p, target.R, start, solved);
    ASSERT_TRUE(res.converged) << r.name << " trial " << trial << " q " << original.transpose();
    const Pose reached = chainPose(chain, base, yaw, solved);
    const double position = (reached.p - target.p).norm(), rotation = rotationAngle(target.R, reached.R);
    // The IK's own FK and the reference agree to rounding (1e-12).
    EXPECT_LE(position, params.tolerance + 1e-12) << r.name << " trial " << trial;
    EXPECT_LE(rotation, params.orientation_tolerance + 1e-12) << r.name << " trial " << trial;
    EXPECT_NEAR(res.error, position, 1e-12);
    EXPECT_NEAR(res.orientation_error, rotation, 1e-12);
    const double sigma = smallestSingularValue(chain, original);
    if (sigma >= 0.05) {
      const double joint = (solved - original).norm();
      EXPECT_LE(joint, std::hypot(position, rotation) / sigma + 1e-9) << r.name << " trial " << trial;
      worst_joint = std::max(worst_joint, joint);
      ++joints_checked;
    }
    worst_position = std::max(worst_position, position);
    worst_rotation = std::max(worst_rotation, rotation);
    worst_iterations = std::max(worst_iterations, res.iterations);
  }
  EXPECT_GE(joints_checked, 150);  // most random legs are well away from a singularity
  EXPECT_LE(worst_iterations, 10);
  std::ostringstream s;
  s << std::scientific << worst_position << " m, " << worst_rotation << " rad, " << worst_joint << " rad";
  RecordProperty("worst_position_rotation_joint", s.str());
  RecordProperty("worst_newton_iterations", worst_iterations);
  RecordProperty("joints_checked", joints_checked);
}

// Landing targets over the planner's step limits relative to the stance foot
// [facts: x +-0.22 m, y 0.24 m to the robot's limit], in the base's heading at
// a random yaw, the base half way between the feet at its standing height;
// the default rotation target is Rz(yaw): the sole level, heading yaw.
TEST_P(LegIkSurface, LevelSoleTargetsHeadWithTheBase) {
  const Robot r = robotNamed(GetParam());
  const model::Model& m = modelOf(r);
  LegIk ik(m, r.biped);
  const Eigen::VectorXd guess = standingJoints(m, r);
  Eigen::VectorXd solved(6);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int solved_count = 0, worst_iterations = 0, outside_limits = 0;
  double worst_tilt = 0.0, worst_heading = 0.0;
  for (Side swing : kSides) {
    const double sign = swing == Side::Left ? 1.0 : -1.0;
    for (int ix = 0; ix <= 4; ++ix) {
      for (int iy = 0; iy <= 4; ++iy) {
        const double yaw = std::numbers::pi * (2.0 * unit(rng) - 1.0);
        const Eigen::Matrix3d heading = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const double x = -0.22 + 0.11 * ix, y = 0.24 + (r.step_y_max - 0.24) * 0.25 * iy;
        const Eigen::Vector3d stance(0.3, 0.0, r.contact_height);
        const Eigen::Vector3d target = stance + heading * Eigen::Vector3d(x, sign * y, 0.0);
        Eigen::Vector3d base = 0.5 * (stance + target);
        base.z() = r.base_height;
        const LegIkResult res = ik.solve(swing, base, yaw, target, guess, solved);
        ASSERT_TRUE(res.converged) << r.name << " x " << x << " y " << y << " yaw " << yaw;
        if (!res.within_limits) ++outside_limits;
        const Pose reached = chainPose(r.chains[index(swing)], base, yaw, solved);
        EXPECT_LE((reached.p - target).norm(), 1e-6 + 1e-12);
        const double tilt = (reached.R.col(2) - Eigen::Vector3d::UnitZ()).norm();
        const double heading_error =
            std::abs(std::remainder(std::atan2(reached.R(1, 0), reached.R(0, 0)) - yaw, 2.0 * std::numbers::pi));
        EXPECT_LE(tilt, 1e-6) << r.name << " x " << x << " y " << y;
        EXPECT_LE(heading_error, 1e-6) << r.name << " x " << x << " y " << y;
        worst_tilt = std::max(worst_tilt, tilt);
        worst_heading = std::max(worst_heading, heading_error);
        worst_iterations = std::max(worst_iterations, res.iterations);
        ++solved_count;
      }
    }
  }
  EXPECT_EQ(solved_count, 2 * 5 * 5);
  EXPECT_EQ(outside_limits, 0);
  std::ostringstream s;
  s << std::scientific << worst_tilt << ", " << worst_heading << " rad";
  RecordProperty("worst_tilt_heading", s.str());
  RecordProperty("worst_newton_iterations", worst_iterations);
}

TEST_P(LegIkSurface, UnreachableTargetIsReportedAndFinite) {
  const Robot r = robotNamed(GetParam());
  const model::Model& m = modelOf(r);
  const LegIkParams params;
  LegIk ik(m, r.biped, params);
  const Eigen::VectorXd guess = standingJoints(m, r);
  Eigen::VectorXd solved(6);
  const Eigen::Vector3d base(0.0, 0.0, r.base_height);
  // 2 m in front of the base at the ground: twice the leg's length away.
  for (Side s : kSides) {
    const LegIkResult res = ik.solve(s, base, 0.4, base + Eigen::Vector3d(2.0, 0.0, -r.base_height), guess, solved);
    EXPECT_FALSE(res.converged);
    EXPECT_EQ(res.iterations, params.max_iterations);
    EXPECT_TRUE(solved.allFinite()) << solved.transpose();
    EXPECT_TRUE(std::isfinite(res.error) && std::isfinite(res.orientation_error));
    EXPECT_GT(res.error, 1.0);
  }
}

TEST_P(LegIkSurface, SolveDoesNotAllocate) {
  const Robot r = robotNamed(GetParam());
  const model::Model& m = modelOf(r);
  LegIk ik(m, r.biped);
  const Eigen::VectorXd guess = standingJoints(m, r);
  Eigen::VectorXd solved(6);
  const Eigen::Vector3d base(0.0, 0.0, r.base_height), target(0.1, 0.3, r.contact_height);
  const Eigen::Matrix3d tilted = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  test::AllocationCounter counter;
  const LegIkResult level = ik.solve(Side::Left, base, 0.2, target, guess, solved);
  const LegIkResult slope = ik.solve(Side::Left, base, 0.0, target, tilted, guess, solved);
  const LegIkResult far = ik.solve(Side::Right, base, 0.0, base + Eigen::Vector3d(2.0, 0.0, 0.0), guess, solved);
  const long count = counter.count();
  EXPECT_TRUE(level.converged);
  EXPECT_TRUE(slope.converged);
  EXPECT_FALSE(far.converged);
  EXPECT_EQ(count, 0);
}

INSTANTIATE_TEST_SUITE_P(Humanoids, LegIkSurface, ::testing::Values("valkyrie", "atlas"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// Mercury's point feet: the foot's orientation is not the leg's to set.
TEST(LegIkPoint, RotationTargetNeedsASurfaceFoot) {
  const model::Model m = model::loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf");
  LegIk ik(m, mercuryBiped());
  const Eigen::VectorXd guess = Eigen::VectorXd::Zero(m.nj);
  Eigen::VectorXd solved(3);
  EXPECT_THROW(ik.solve(Side::Left, Eigen::Vector3d(0.0, 0.0, 0.89), 0.0, Eigen::Vector3d(0.0, 0.1, 0.05),
                        Eigen::Matrix3d::Identity(), guess, solved),
               std::invalid_argument);
  const LegIkResult r = ik.solve(Side::Left, Eigen::Vector3d(0.0, 0.0, 0.89), 0.0, Eigen::Vector3d(0.0, 0.1, 0.05),
                                 guess, solved);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.orientation_error, 0.0);
}

}  // namespace
}  // namespace pab::control
