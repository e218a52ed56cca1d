#pragma once
// The plain structs that cross the backend boundary every control tick (see
// shared design, "The tick, as data"). The ODE simulator, the hardware link
// and the controller all speak these; nothing else is shared between them.
// Buffers are sized once by resize(); the tick only writes into them.

#include <Eigen/Core>

#include <array>
#include <vector>

namespace pab {

struct ImuReading {
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();     // [rad/s] IMU frame
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();  // [m/s^2] IMU frame, specific force
};

struct LedReading {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] world (MoCap frame)
  bool visible = false;                                // occluded LEDs report false
};

// What the robot (real or simulated) reports at one tick. Joint vectors are in
// the robot's actuated-joint order (robot.yaml `actuated_joints`).
struct SensorData {
  double time = 0.0;                 // [s] since the backend started
  Eigen::VectorXd motor_position;    // [rad] joint-side motor angle (encoder / ratio)
  Eigen::VectorXd motor_velocity;    // [rad/s]
  Eigen::VectorXd joint_position;    // [rad] absolute joint encoder
  Eigen::VectorXd spring_deflection; // [rad] SEA spring, motor minus joint
  ImuReading imu;
  std::array<bool, 2> foot_contact{false, false};  // contact switches (right, left)
  std::vector<LedReading> leds;      // MoCap LEDs in robot.yaml order; empty without MoCap
  double mocap_time = -1.0;          // [s] stamp of the latest MoCap packet, < 0 if none yet

  void resize(Eigen::Index joints, std::size_t led_count) {
    motor_position.setZero(joints);
    motor_velocity.setZero(joints);
    joint_position.setZero(joints);
    spring_deflection.setZero(joints);
    leds.assign(led_count, LedReading{});
  }
};

// What the controller asks for at one tick: the low-level PD on motor position
// tracks q_desired / qdot_desired and adds tau_feedforward (as current).
struct JointCommand {
  Eigen::VectorXd q_desired;        // [rad]
  Eigen::VectorXd qdot_desired;     // [rad/s]
  Eigen::VectorXd tau_feedforward;  // [N m] from the WBDC
  void resize(Eigen::Index joints) {
    q_desired.setZero(joints);
    qdot_desired.setZero(joints);
    tau_feedforward.setZero(joints);
  }
};

// Simulator-only truth, for logging and the `oracle` estimator (tests and
// ablations). Project convention: q = [p (3), quat w x y z (4), joints],
// v = [world linear (3), world angular (3), joints].
struct GroundTruth {
  Eigen::VectorXd q;
  Eigen::VectorXd v;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // [m] world
  void resize(Eigen::Index joints) {
    q.setZero(7 + joints);
    v.setZero(6 + joints);
  }
};

}  // namespace pab
