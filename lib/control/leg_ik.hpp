#pragma once
// Swing-leg inverse kinematics with the base assumed upright (paper Sec.
// III-A: "an IK is performed on the swing foot while assuming that the robot's
// base orientation is aligned vertically"): the base is placed at a given
// position with roll = pitch = 0 and the given yaw, the other joints keep their
// values, and Newton's method moves the leg's joints until the foot contact
// point reaches the target (tolerance 1e-6 m, facts). Point feet only (3-D
// position); the 6-D foot pose for surface feet is not implemented yet.
// Buffers are sized at construction; solve() does not allocate.

#include <Eigen/Core>

#include "control/biped.hpp"
#include "control/pseudo_inverse.hpp"
#include "model/data.hpp"
#include "model/model.hpp"

namespace pab::control {

struct LegIkParams {
  double tolerance = 1e-6;  // m, foot position error [facts]
  int max_iterations = 50;  // chosen: Newton needs 3-6 near the solution; the rest is the damped approach
  // rad, largest joint change per iteration. Chosen: keeps far targets from
  // jumping to the other knee branch.
  double max_step = 0.3;
  double threshold = 1e-7;  // singular value cut-off of the leg Jacobian (as single support)
};

struct LegIkResult {
  bool converged = false;
  int iterations = 0;
  double error = 0.0;         // m, final foot position error
  bool within_limits = false;  // every leg joint inside its URDF limits
};

class LegIk {
 public:
  LegIk(const model::Model& model, const BipedDefinition& biped, const LegIkParams& params = {});

  // Leg joints (in the leg's joint order) that put side's foot at foot_target
  // (world), starting from guess_joints (all nj actuated joints: the other leg
  // and the start of this one).
  LegIkResult solve(Side side, const Eigen::Vector3d& base_position, double base_yaw,
                    const Eigen::Vector3d& foot_target, const Eigen::Ref<const Eigen::VectorXd>& guess_joints,
                    Eigen::Ref<Eigen::VectorXd> leg_joints);

 private:
  const model::Model& model_;
  model::Data data_;
  ResolvedBiped biped_;
  LegIkParams params_;
  Eigen::VectorXd q_;       // nq work configuration
  Eigen::MatrixXd J_;       // 3 x nv
  Eigen::MatrixXd J_leg_;   // 3 x leg joints (the larger leg)
  PseudoInverse pinv_right_, pinv_left_;
  Eigen::VectorXd step_;
};

}  // namespace pab::control
