#pragma once
// Where a step's landing error comes from. Five foot positions, each the
// forward kinematics on the estimated base at touch-down, lead from the
// planner's target to where the foot came down:
//   the target (the IK placed the final joints there from the base it was
//     given, upright, Sec. III-A's assumption: by default the planner's
//     predicted base at the switch);
//   the final joints on the base where it is, upright;
//   the final joints with the swing's last tilt correction, on the base as it
//     is tilted;
//   the last command sent (short of the final joints when the contact switch
//     ended the swing early);
//   the measured joints (the estimated foot).
// Each part is the move between two consecutive positions, target side minus
// foot side (x-y, world), so the four add up to planned - estimated foot.
// The base part also holds what else changed since the plan: the IK's own
// residual (1e-6 m when it converged), the heading's turn, and, without
// landing_ik_at_predicted_base, the base's motion since the plan. The tilt
// part is exact for Eq. 31 (constant joint offsets for a tilt); the LegIk
// ablation's correction depends on the joints it was solved at, so for a
// swing cut short part of its tilt lands in the unfinished swing.

#include <Eigen/Core>

#include "control/biped.hpp"
#include "model/data.hpp"
#include "model/model.hpp"

namespace pab::control {

struct LandingErrorParts {
  Eigen::Vector2d base_prediction = Eigen::Vector2d::Zero();  // [m] the base is not where the planner predicted
  Eigen::Vector2d tilt = Eigen::Vector2d::Zero();             // [m] the base's tilt, less what Eq. 31 corrects
  Eigen::Vector2d unfinished_swing = Eigen::Vector2d::Zero(); // [m] the contact came before the trajectory's end
  Eigen::Vector2d tracking = Eigen::Vector2d::Zero();         // [m] the joints did not follow their command
  Eigen::Vector2d sum() const { return base_prediction + tilt + unfinished_swing + tracking; }
};

// Buffers sized at construction; compute() does not allocate.
class LandingErrorDecomposition {
 public:
  explicit LandingErrorDecomposition(const model::Model& model);

  // q_estimate: the estimated configuration at touch-down (nq), whose foot
  // (x-y, the forward kinematics of q_estimate) is estimated_foot. Leg
  // vectors in the leg's joint order: final_joints, the swing trajectory's
  // end; tilt_correction, what the last command added to its trajectory for
  // the tilt (zero without Eq. 31); commanded, the last command sent.
  LandingErrorParts compute(const ResolvedLeg& leg, const Eigen::VectorXd& q_estimate,
                            const Eigen::Vector2d& planned, const Eigen::Vector2d& estimated_foot,
                            const Eigen::Ref<const Eigen::VectorXd>& final_joints,
                            const Eigen::Ref<const Eigen::VectorXd>& tilt_correction,
                            const Eigen::Ref<const Eigen::VectorXd>& commanded);

 private:
  // The foot (x-y) with the leg's joints set to `joints` on the estimated base
  // (its orientation replaced by its heading alone when `upright`, which
  // stays in q_: compute() takes the upright position last).
  Eigen::Vector2d footWith(const ResolvedLeg& leg, const Eigen::Ref<const Eigen::VectorXd>& joints, bool upright);

  const model::Model& model_;
  model::Data data_;
  Eigen::VectorXd q_;      // nq, the estimate with substitutions
  Eigen::VectorXd leg_;    // nj (no leg is longer), scratch
};

}  // namespace pab::control
