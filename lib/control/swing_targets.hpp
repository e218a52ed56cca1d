#pragma once
// Cartesian swing-foot targets (paper Sec. III-A; facts "Kinematics controller
// and swing leg"): the default landing location is a fixed offset from the
// base, (-0.07, +-0.13) m in the base's heading frame, on the ground, as the
// facts' release does (the paper's text says from the stance foot frame;
// with the facts' offsets that falls at step 5, docs/case1-case2.md); the
// retract (mid-swing) location is the x-y midpoint of the swing foot's start
// and that default location, raised by the swing height.

#include <Eigen/Core>

#include <cstdint>

#include "control/side.hpp"

namespace pab::control {

// Where the swing's ground height comes from: the height its landing aims
// at and its mid-swing apex rises from.
enum class LandingHeight : std::uint8_t {
  // The paper's (Sec. III-A, a landing "a fixed offset from the stance foot
  // frame"): the stance foot frame as the estimate puts it now, on its loaded
  // leg, whose spring deflection the encoders do not see (with the kinematics
  // estimator, the frame it anchored at the contact switch).
  StanceFoot,
  // An ablation: the stance foot's estimated height when its contact switch
  // closed, its leg still unloaded (the current estimate until its first).
  StanceTouchDown,
};

struct SwingTargetParams {
  double landing_offset_x = -0.07;  // m, from the base, forward [facts]
  double landing_offset_y = 0.13;   // m, from the base, outward (+y left, -y right) [facts]
  double swing_height = 0.1;        // m, above the ground at mid swing [facts]
  LandingHeight landing_height = LandingHeight::StanceFoot;  // the paper's
};

// Default landing point: base x-y + Rz(yaw) (dx, +-dy), at height ground_z.
Eigen::Vector3d defaultLandingLocation(const SwingTargetParams& params, Side side, const Eigen::Vector3d& base_position,
                                       double base_yaw, double ground_z);

// Retract point: x-y midpoint of foot_start and the default landing point, at
// ground_z + swing_height.
Eigen::Vector3d retractLocation(const SwingTargetParams& params, Side side, const Eigen::Vector3d& foot_start,
                                const Eigen::Vector3d& base_position, double base_yaw, double ground_z);

}  // namespace pab::control
