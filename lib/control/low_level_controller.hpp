#pragma once
// Low-level joint servo (paper Sec. III-C): PD on the motor encoder, converted
// to joint coordinates through the transmission ratio (spring deflection
// ignored, as the paper does), plus the WBDC torque as a feed-forward current.
// Both the simulated SEA (lib/sim) and the hardware bridge emulator run this
// same code, once per actuated joint and servo tick.
//
// Units: the PD gains are joint-side (N m per joint rad, N m s per joint rad):
// the PD torque and the feed-forward torque are summed at the joint and the sum
// becomes one motor current, i = tau / (N kt eta), clipped to the limit.

#include <Eigen/Core>
#include <vector>

namespace pab::control {

// One series-elastic actuator, motor side. Defaults: Mercury's Meka SEA
// (facts file, "Actuator (Meka SEA) figures").
struct ActuatorParams {
  double gear_ratio = 102.92;      // -, transmission ratio N: motor rad per joint rad [facts]
  double torque_constant = 0.217;  // kt, N m/A at the motor [facts]
  double efficiency = 0.85;        // eta, drivetrain efficiency [facts]
  double current_limit = 3.0;      // A, symmetric clip [facts]
};

// Joint-side PD gains of the servo. Not in the facts file (its Kp/Kd ranges
// are the WBDC task gains, in 1/s^2 and 1/s). Chosen: with about 1 kg m^2 of
// leg inertia about the hip, Kp 300 N m/rad and Kd 10 N m s/rad give the same
// closed-loop numbers as the task gains Kp 300 (the facts' stance-config gain)
// and Kd 10 (chosen, within the facts' swing/transition Kd range 5-15).
struct ServoGains {
  double kp = 300.0;  // N m / rad (joint angle)
  double kd = 10.0;   // N m s / rad (joint velocity)
  // Per actuated joint, overriding kp / kd (empty: kp / kd on every joint).
  // Torque-controlled humanoids only (the simulator's joint_torque mode): a
  // 0.006 kg m^2 forearm and a 0.5 kg m^2 thigh cannot share one explicit PD
  // at 1 kHz (kd h / I must stay well below 1).
  std::vector<double> kp_joint, kd_joint;
  double kpOf(int joint) const { return kp_joint.empty() ? kp : kp_joint[static_cast<std::size_t>(joint)]; }
  double kdOf(int joint) const { return kd_joint.empty() ? kd : kd_joint[static_cast<std::size_t>(joint)]; }
};

struct JointServoParams {
  ActuatorParams actuator;
  ServoGains gains;
};

// What one servo tick reads: the desired joint state from the controller and
// the motor encoder.
struct ServoInput {
  double q_des = 0.0;      // rad, joint
  double qdot_des = 0.0;   // rad/s, joint
  double tau_ff = 0.0;     // N m, joint (WBDC feed-forward)
  double motor_pos = 0.0;  // rad, motor shaft
  double motor_vel = 0.0;  // rad/s, motor shaft
};

struct ServoOutput {
  double current = 0.0;            // A, the command (clipped)
  double current_unclipped = 0.0;  // A, before the clip (for logging)
  double joint_pos = 0.0;          // rad, motor_pos / N
  double joint_vel = 0.0;          // rad/s, motor_vel / N
  double tau_pd = 0.0;             // N m, joint-side PD torque
  bool saturated = false;          // the clip was active
};

// Joint angle from the motor angle: theta / N (spring deflection ignored).
inline double jointFromMotor(const ActuatorParams& a, double motor) { return motor / a.gear_ratio; }

// Motor current that produces the joint torque tau through the drivetrain:
// tau / (N kt eta), unclipped.
inline double currentForTorque(const ActuatorParams& a, double tau) {
  return tau / (a.gear_ratio * a.torque_constant * a.efficiency);
}

// One servo tick of one joint. Pure function, no state, no allocation.
ServoOutput servoTick(const JointServoParams& params, const ServoInput& in);

// All actuated joints at once, for backends that hold vectors. Sized at
// construction; update() does not allocate.
class LowLevelController {
 public:
  explicit LowLevelController(std::vector<JointServoParams> joints);

  int jointCount() const { return static_cast<int>(joints_.size()); }
  const JointServoParams& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }

  // Writes one current per joint into current (A). Returns how many joints were
  // clipped at their current limit this tick.
  int update(const Eigen::Ref<const Eigen::VectorXd>& q_des,
             const Eigen::Ref<const Eigen::VectorXd>& qdot_des,
             const Eigen::Ref<const Eigen::VectorXd>& tau_ff,
             const Eigen::Ref<const Eigen::VectorXd>& motor_pos,
             const Eigen::Ref<const Eigen::VectorXd>& motor_vel,
             Eigen::Ref<Eigen::VectorXd> current);

 private:
  std::vector<JointServoParams> joints_;
};

}  // namespace pab::control
