#include "control/fall_detector.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace pab::control {

bool FallDetector::check(const Eigen::Ref<const Eigen::VectorXd>& q, double time, long steps) {
  if (status_.fallen) return true;
  const Eigen::Matrix3d R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  // Roll and pitch of R = Rz(yaw) Ry(pitch) Rx(roll).
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  status_.too_low = q[2] < params_.min_base_height;
  status_.tilted = std::abs(roll) > params_.max_tilt || std::abs(pitch) > params_.max_tilt;
  if (status_.too_low || status_.tilted) {
    status_.fallen = true;
    status_.time = time;
    status_.step = steps;
  }
  return status_.fallen;
}

}  // namespace pab::control
