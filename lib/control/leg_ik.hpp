#pragma once
// Swing-leg inverse kinematics with the base assumed upright (paper Sec.
// III-A: "an IK is performed on the swing foot while assuming that the robot's
// base orientation is aligned vertically"): the base is placed at a given
// position with roll = pitch = 0 and the given yaw, the other joints keep their
// values, and Newton's method (truncated pseudo-inverse, clamped steps) moves
// the leg's joints until the foot reaches the target.
//   Point feet (Mercury): the contact point's 3-D position (tolerance 1e-6 m,
//     facts).
//   Surface feet (Valkyrie, Atlas): the full 6-D pose of the foot's contact
//     frame (facts: "swing-leg IK solves the full 6-D foot pose"). The error
//     is [p_d - p; w_e] with w_e the rotation vector of R_d R^T (world frame,
//     as the kinematics controller's w_e), against the frame Jacobian
//     [linear; angular] (world) restricted to the leg's joints. By default
//     R_d = Rz(base_yaw): the sole level, heading with the base.
// Buffers are sized at construction (6 rows if a foot is a surface, else 3);
// solve() does not allocate.

#include <Eigen/Core>

#include "control/biped.hpp"
#include "control/pseudo_inverse.hpp"
#include "model/data.hpp"
#include "model/model.hpp"

namespace pab::control {

struct LegIkParams {
  double tolerance = 1e-6;  // m, foot position error [facts]
  // rad, foot orientation error (surface feet only). Chosen: the facts give
  // only the position tolerance; 1e-6 rad tilts a sole point 0.2 m from the
  // frame (Valkyrie's toe) by 2e-7 m, below the position tolerance.
  double orientation_tolerance = 1e-6;
  int max_iterations = 50;  // chosen: Newton needs 3-6 near the solution; the rest is the damped approach
  // rad, largest joint change per iteration. Chosen: keeps far targets from
  // jumping to the other knee branch.
  double max_step = 0.3;
  double threshold = 1e-7;  // singular value cut-off of the leg Jacobian (as single support)
};

struct LegIkResult {
  bool converged = false;
  int iterations = 0;
  double error = 0.0;              // m, final foot position error
  double orientation_error = 0.0;  // rad, final foot rotation error |w_e| (0 for point feet: not controlled)
  bool within_limits = false;      // every leg joint inside its URDF limits
};

class LegIk {
 public:
  LegIk(const model::Model& model, const BipedDefinition& biped, const LegIkParams& params = {});

  // Leg joints (in the leg's joint order) that put side's foot at foot_target
  // (world), starting from guess_joints (all nj actuated joints: the other leg
  // and the start of this one). A surface foot's contact frame also gets the
  // orientation Rz(base_yaw) (level sole).
  LegIkResult solve(Side side, const Eigen::Vector3d& base_position, double base_yaw,
                    const Eigen::Vector3d& foot_target, const Eigen::Ref<const Eigen::VectorXd>& guess_joints,
                    Eigen::Ref<Eigen::VectorXd> leg_joints);

  // The leg joints that keep the foot where `leg_joints` put it relative to an
  // upright base, when the base is tilted by `tilt` (its rotation relative to
  // the upright, heading-aligned frame: roll and pitch only). leg_joints is
  // read and overwritten; the other joints come from guess_joints. Eq. 31
  // generalised: the paper's gains on abduction and hip pitch approximate it.
  LegIkResult holdFootUnderTilt(Side side, const Eigen::Matrix3d& tilt,
                                const Eigen::Ref<const Eigen::VectorXd>& guess_joints,
                                Eigen::Ref<Eigen::VectorXd> leg_joints);

  // Surface feet only (throws std::invalid_argument for a point foot, whose
  // orientation the leg cannot set): the contact frame's target rotation
  // (world) is given, e.g. a sole on a slope.
  LegIkResult solve(Side side, const Eigen::Vector3d& base_position, double base_yaw,
                    const Eigen::Vector3d& foot_target, const Eigen::Matrix3d& foot_rotation,
                    const Eigen::Ref<const Eigen::VectorXd>& guess_joints, Eigen::Ref<Eigen::VectorXd> leg_joints);

 private:
  // q_ = [base_position, Rz(base_yaw), guess_joints].
  void placeBase(const Eigen::Vector3d& base_position, double base_yaw,
                 const Eigen::Ref<const Eigen::VectorXd>& guess_joints);
  void solvePoint(const ResolvedLeg& leg, PseudoInverse& pinv, const Eigen::Vector3d& foot_target,
                  LegIkResult& result);
  void solveSurface(const ResolvedLeg& leg, PseudoInverse& pinv, const Eigen::Vector3d& foot_target,
                    const Eigen::Matrix3d& foot_rotation, LegIkResult& result);
  // Copies the leg's joints out of q_ and checks their limits.
  void readLeg(const ResolvedLeg& leg, Eigen::Ref<Eigen::VectorXd> leg_joints, LegIkResult& result) const;

  const model::Model& model_;
  model::Data data_;
  ResolvedBiped biped_;
  LegIkParams params_;
  Eigen::VectorXd q_;       // nq work configuration
  Eigen::MatrixXd J_;       // rows x nv (rows: 6 if a foot is a surface, else 3)
  Eigen::MatrixXd J_leg_;   // rows x leg joints (the larger leg)
  PseudoInverse pinv_right_, pinv_left_;  // each leg's contact rows x its joints
  Eigen::VectorXd step_;
};

}  // namespace pab::control
