#include "control/walking_controller_params.hpp"

namespace pab::control {

WalkingControllerParams mercuryWalkingControllerParams() {
  WalkingControllerParams p;
  p.biped = mercuryBiped();
  p.limits = mercuryJointLimits();
  // Eq. 31 gains per radian of the rotation-vector tilt. The release's -2.0 /
  // -3.0 acted on quaternion components (sin(angle / 2)), i.e. -1.0 / -1.5
  // per radian (see swing_adjustment.hpp). Roll: -1.0, the release's gain.
  // Pitch: -1.0, the pure kinematic compensation (a leg hanging from a body
  // pitched by psi moves its foot by L psi; -psi at the hip cancels it)
  // instead of the release's -1.5, which over-compensated on the simulated
  // robot: with the oracle over 200 steps the foot landed 1.2 cm short in x
  // on average and the median landing error was 0.0149 m; with -1.0 it is
  // 0.0079 m (tests/integration/closed_loop/stepping_test.cpp).
  p.swing_adjustment.k_roll = -1.0;
  p.swing_adjustment.k_pitch = -1.0;
  // N, normal-force bound of a foot in full contact while walking. The facts
  // give only the ramps (10 -> 200 N at lift-up, 90 <-> 10 N in transitions);
  // a single stance foot carries the whole 199 N weight plus the swing leg's
  // and the landing's dynamics, so a 200 N bound would make the QP relax the
  // base instead. Chosen: twice the weight.
  p.state_machine.walk.support_force_bound = 400.0;
  return p;
}

}  // namespace pab::control
