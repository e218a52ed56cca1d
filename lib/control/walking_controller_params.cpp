#include "control/walking_controller_params.hpp"

namespace pab::control {

WalkingControllerParams mercuryWalkingControllerParams() {
  WalkingControllerParams p;
  p.biped = mercuryBiped();
  p.limits = mercuryJointLimits();
  // Eq. 31 gains per radian of the rotation-vector tilt. The release's -2.0 /
  // -3.0 acted on quaternion components (sin(angle / 2)), i.e. -1.0 / -1.5
  // per radian (see swing_adjustment.hpp); these are the same gains.
  p.swing_adjustment.k_roll = -1.0;
  p.swing_adjustment.k_pitch = -1.5;
  // N, normal-force bound of a foot in full contact while walking. The facts
  // give only the ramps (10 -> 200 N at lift-up, 90 <-> 10 N in transitions);
  // a single stance foot carries the whole 199 N weight plus the swing leg's
  // and the landing's dynamics, so a 200 N bound would make the QP relax the
  // base instead. Chosen: twice the weight.
  p.state_machine.walk.support_force_bound = 400.0;
  return p;
}

}  // namespace pab::control
