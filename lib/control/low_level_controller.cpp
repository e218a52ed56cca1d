#include "control/low_level_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace pab::control {

ServoOutput servoTick(const JointServoParams& params, const ServoInput& in) {
  const ActuatorParams& a = params.actuator;
  ServoOutput out;
  out.joint_pos = jointFromMotor(a, in.motor_pos);
  out.joint_vel = jointFromMotor(a, in.motor_vel);
  out.tau_pd = params.gains.kp * (in.q_des - out.joint_pos) + params.gains.kd * (in.qdot_des - out.joint_vel);
  out.current_unclipped = currentForTorque(a, in.tau_ff + out.tau_pd);
  out.current = std::clamp(out.current_unclipped, -a.current_limit, a.current_limit);
  out.saturated = out.current != out.current_unclipped;
  return out;
}

LowLevelController::LowLevelController(std::vector<JointServoParams> joints) : joints_(std::move(joints)) {
  for (const JointServoParams& j : joints_) {
    const ActuatorParams& a = j.actuator;
    if (!(a.gear_ratio > 0.0 && a.torque_constant > 0.0 && a.efficiency > 0.0 && a.efficiency <= 1.0 &&
          a.current_limit > 0.0 && j.gains.kp >= 0.0 && j.gains.kd >= 0.0)) {
      throw std::invalid_argument("LowLevelController: actuator figures must be positive, 0 < efficiency <= 1, gains >= 0");
    }
  }
}

int LowLevelController::update(const Eigen::Ref<const Eigen::VectorXd>& q_des,
                               const Eigen::Ref<const Eigen::VectorXd>& qdot_des,
                               const Eigen::Ref<const Eigen::VectorXd>& tau_ff,
                               const Eigen::Ref<const Eigen::VectorXd>& motor_pos,
                               const Eigen::Ref<const Eigen::VectorXd>& motor_vel,
                               Eigen::Ref<Eigen::VectorXd> current) {
  int saturated = 0;
  for (int i = 0; i < jointCount(); ++i) {
    const ServoOutput out = servoTick(joints_[static_cast<std::size_t>(i)],
                                      {q_des[i], qdot_des[i], tau_ff[i], motor_pos[i], motor_vel[i]});
    current[i] = out.current;
    saturated += out.saturated ? 1 : 0;
  }
  return saturated;
}

}  // namespace pab::control
