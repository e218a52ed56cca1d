#pragma once
// Attitude from an IMU: tilt from gravity at rest, then gyro integration.
// Body-frame rates act on the right (R <- R exp([w]x dt)) because a strapdown
// gyro measures the angular velocity in its own frame.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pab::estimation {

// The orientation (base to world) whose world z axis, seen in the body, is
// along `specific_force_body` (an accelerometer at rest reads +g up), with the
// given yaw: R = Rz(yaw) Ry(pitch) Rx(roll), roll = atan2(f_y, f_z),
// pitch = atan2(-f_x, sqrt(f_y^2 + f_z^2)). Yaw is unobservable from gravity.
Eigen::Quaterniond orientationFromGravity(const Eigen::Vector3d& specific_force_body, double yaw);

// One gyro step: q <- q exp(w dt / 2) with w the body-frame rate held over dt
// (exact for a rate constant over the step), renormalised.
Eigen::Quaterniond integrateBodyRate(const Eigen::Quaterniond& orientation,
                                     const Eigen::Vector3d& body_rate, double dt);

// Z-Y-X Euler angles (roll, pitch, yaw) of a base-to-world rotation, the
// convention of orientationFromGravity.
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& rotation);

}  // namespace pab::estimation
