#include "sim/sea_actuator.hpp"

#include <algorithm>
#include <unsupported/Eigen/MatrixFunctions>

namespace pab::sim {

SeaActuator::SeaActuator(const ActuatorParams& params, double time_step) : params_(params) {
  const double n = params.gear_ratio;
  const double inertia = params.rotor_inertia * n * n;
  const double rotor_damping = params.rotor_damping * n * n;
  const double k = params.spring_stiffness;
  const double c = params.spring_damping;

  Eigen::Matrix2d a;
  a << 0.0, 1.0, -k / inertia, -(c + rotor_damping) / inertia;
  Eigen::Matrix<double, 2, 3> b;
  b << 0.0, 0.0, 0.0, params.efficiency * n * params.torque_constant / inertia, k / inertia, c / inertia;

  // Augmented system z = [x; u; w] with x' = A x + B u, u' = 0, w' = x: its
  // exponential over one step holds Phi, Gamma (x(h)) and the integrals of x (w(h)).
  Eigen::Matrix<double, 7, 7> augmented = Eigen::Matrix<double, 7, 7>::Zero();
  augmented.block<2, 2>(0, 0) = a;
  augmented.block<2, 3>(0, 2) = b;
  augmented.block<2, 2>(5, 0) = Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 7, 7> exponential = (augmented * time_step).exp();
  phi_ = exponential.block<2, 2>(0, 0);
  gamma_ = exponential.block<2, 3>(0, 2);
  psi_ = exponential.block<2, 2>(5, 0) / time_step;
  lambda_ = exponential.block<2, 3>(5, 2) / time_step;
}

double SeaActuator::limitCurrent(double commanded) const {
  return std::clamp(commanded, -params_.current_limit, params_.current_limit);
}

double SeaActuator::springTorque(const SeaState& motor, double q, double qdot) const {
  return params_.spring_stiffness * (motor.position - q) + params_.spring_damping * (motor.velocity - qdot);
}

double SeaActuator::step(SeaState& motor, double current, double q, double qdot) const {
  const Eigen::Vector2d x(motor.position, motor.velocity);
  const Eigen::Vector3d u(current, q, qdot);
  const Eigen::Vector2d mean = psi_ * x + lambda_ * u;
  const Eigen::Vector2d next = phi_ * x + gamma_ * u;
  motor.position = next(0);
  motor.velocity = next(1);
  return springTorque(SeaState{mean(0), mean(1)}, q, qdot);
}

double SeaActuator::stallTorque(double current) const {
  return params_.efficiency * params_.gear_ratio * params_.torque_constant * current;
}

}  // namespace pab::sim
