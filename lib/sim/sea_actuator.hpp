#pragma once
// Series-elastic actuator (Meka SEA): a current-driven motor behind a gear,
// connected to the joint through a spring and damper.
//
// In joint-side coordinates (phi = rotor angle / N, the gear output angle):
//   J_r phi'' = eta N K_t i - tau_s - b_r phi'         J_r = J N^2, b_r = b_m N^2
//   tau_s     = k (phi - q) + c (phi' - q')            torque the spring puts on the joint
// The efficiency eta scales the drive torque (a forward-driving loss model).
// The motor is linear, so over one step with the joint (q, q') and the current
// held it is integrated exactly (zero-order-hold discretisation by matrix
// exponential, computed once); the spring torque handed to ODE is its exact
// average over the step, so the work it does matches the motor side.

#include <Eigen/Core>

#include "sim/sim_params.hpp"

namespace pab::sim {

struct SeaState {
  double position = 0.0;  // rad, gear output angle phi (rotor angle / gear ratio)
  double velocity = 0.0;  // rad/s
};

class SeaActuator {
 public:
  SeaActuator(const ActuatorParams& params, double time_step);

  // The current the amplifier delivers: the command clamped to the current limit.
  double limitCurrent(double commanded) const;

  // Spring torque on the joint at this instant (N m).
  double springTorque(const SeaState& motor, double q, double qdot) const;

  // Advances `motor` by one time step with the current `current` (A, already
  // limited) and the joint held at (q, qdot); returns the step-averaged
  // spring torque on the joint (N m).
  double step(SeaState& motor, double current, double q, double qdot) const;

  // Steady-state spring torque for a constant current with the joint held.
  double stallTorque(double current) const;

  const ActuatorParams& params() const { return params_; }

 private:
  ActuatorParams params_;
  // x = [phi, phi'], u = [i, q, q']: x+ = Phi x + Gamma u, mean(x) = Psi x + Lambda u.
  Eigen::Matrix2d phi_;
  Eigen::Matrix<double, 2, 3> gamma_;
  Eigen::Matrix2d psi_;
  Eigen::Matrix<double, 2, 3> lambda_;
};

}  // namespace pab::sim
