#pragma once
// Swing-leg trajectory adjustment, paper Eq. 31 (Sec. V-C):
//   q_abd^d = s_abd(t) + K_phi * phi,   q_hip^d = s_hip(t) + K_psi * psi,
// applied after the landing target is planned (second half of the swing).
// phi and psi are the roll and pitch angles of the body's orientation error:
// the x and y components of the rotation vector log(R_d^T R), in the target's
// frame (the walking controller's target is the heading, so these are roll
// about the heading's x and pitch about its y, the axes the abduction and hip
// turn about), so phi > 0 means the body is rolled about +x beyond its target. The release used
// the quaternion's x and y components instead, which are sin(angle / 2): its
// gains (-2.0, -3.0) acted as about (-1.0, -1.5) per radian. A leg hanging from
// a body rolled by phi moves its foot by about L * phi; an abduction change of
// -phi cancels that exactly, so K = -1 is pure kinematic compensation.

#include <Eigen/Core>

#include <cstdint>

namespace pab::control {

// How the swing leg's joints follow the body's tilt.
enum class SwingAdjustmentMode : std::uint8_t {
  // The paper's Eq. 31: K_phi roll on the abduction, K_psi pitch on the hip.
  Eq31,
  // An ablation, not the paper's: every joint of the swing leg re-solved
  // (LegIk::holdFootUnderTilt) so the foot stays where the joint trajectory
  // puts it relative to an upright base, its height included, which Eq. 31's
  // two gains leave to the tilt (docs/pushed-seeds.md).
  LegIk,
};

struct SwingAdjustmentParams {
  bool enabled = true;        // the paper's case 2 uses it, case 1 does not
  SwingAdjustmentMode mode = SwingAdjustmentMode::Eq31;  // the paper's
  // Per radian of tilt. The facts' release gains, -2.0 and -3.0, acted on
  // quaternion components (sin(angle / 2), half the angle for small tilts),
  // so they are -1.0 and -1.5 per radian. These defaults are that
  // conversion; robot files set their own (Mercury's pitch gain is -1.0,
  // pure kinematic compensation: walking_controller_params.cpp says why).
  double k_roll = -1.0;       // K_phi, rad of abduction per rad of roll [facts: -2.0 per quaternion x]
  double k_pitch = -1.5;      // K_psi, rad of hip per rad of pitch [facts: -3.0 per quaternion y]
};

// Roll (about the target's x) and pitch (about its y) of the body relative to
// its target orientation.
struct BodyTilt {
  double roll = 0.0;   // rad
  double pitch = 0.0;  // rad
};

// x and y components of log(R_d^T R): the body's roll and pitch error.
BodyTilt bodyTiltError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_desired);

// Adds K_phi * roll to q[abduction] and K_psi * pitch to q[hip] when enabled.
// Indices into q (the swing leg's joint vector, or the full actuated vector).
void applySwingAdjustment(const SwingAdjustmentParams& params, const BodyTilt& tilt, int abduction, int hip,
                          Eigen::Ref<Eigen::VectorXd> q);

}  // namespace pab::control
