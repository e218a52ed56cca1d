#include "estimation/orientation.hpp"

#include <algorithm>
#include <cmath>

namespace pab::estimation {

Eigen::Quaterniond orientationFromGravity(const Eigen::Vector3d& f, double yaw) {
  const double roll = std::atan2(f.y(), f.z());
  const double pitch = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

Eigen::Quaterniond integrateBodyRate(const Eigen::Quaterniond& orientation,
                                     const Eigen::Vector3d& body_rate, double dt) {
  const Eigen::Vector3d rotation_vector = body_rate * dt;
  const double angle = rotation_vector.norm();
  // exp of a rotation vector; below 1e-12 rad the axis is meaningless and the
  // step is the identity to machine precision.
  const Eigen::Quaterniond step =
      angle < 1e-12 ? Eigen::Quaterniond::Identity()
                    : Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
  return (orientation * step).normalized();
}

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): R(2,0) = -sin(pitch).
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

}  // namespace pab::estimation
