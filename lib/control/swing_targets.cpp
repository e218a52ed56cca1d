#include "control/swing_targets.hpp"

#include <cmath>

namespace pab::control {

Eigen::Vector3d defaultLandingLocation(const SwingTargetParams& params, Side side, const Eigen::Vector3d& base_position,
                                       double base_yaw, double ground_z) {
  const double dx = params.landing_offset_x;
  const double dy = side == Side::Left ? params.landing_offset_y : -params.landing_offset_y;
  const double c = std::cos(base_yaw), s = std::sin(base_yaw);
  return {base_position.x() + c * dx - s * dy, base_position.y() + s * dx + c * dy, ground_z};
}

Eigen::Vector3d retractLocation(const SwingTargetParams& params, Side side, const Eigen::Vector3d& foot_start,
                                const Eigen::Vector3d& base_position, double base_yaw, double ground_z) {
  const Eigen::Vector3d landing = defaultLandingLocation(params, side, base_position, base_yaw, ground_z);
  return {0.5 * (foot_start.x() + landing.x()), 0.5 * (foot_start.y() + landing.y()), ground_z + params.swing_height};
}

}  // namespace pab::control
