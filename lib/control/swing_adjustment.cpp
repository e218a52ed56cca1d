#include "control/swing_adjustment.hpp"

#include <Eigen/Geometry>

namespace pab::control {

BodyTilt bodyTiltError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_desired) {
  // In the target's frame: the abduction and hip axes turn with the body's
  // heading, so a roll about the heading's x is the abduction's to correct
  // whatever the yaw (log(R R_d^T) would hand it to the hip by sin(yaw)).
  const Eigen::AngleAxisd error(R_desired.transpose() * R);
  const Eigen::Vector3d w = error.angle() * error.axis();
  return {w.x(), w.y()};
}

void applySwingAdjustment(const SwingAdjustmentParams& params, const BodyTilt& tilt, int abduction, int hip,
                          Eigen::Ref<Eigen::VectorXd> q) {
  if (!params.enabled) return;
  q[abduction] += params.k_roll * tilt.roll;
  q[hip] += params.k_pitch * tilt.pitch;
}

}  // namespace pab::control
