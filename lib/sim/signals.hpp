#pragma once
// What flows in and out of the simulated robot each step, in full detail
// (the project-wide, backend-neutral pab::SensorData of common/signals.hpp is
// filled from these by Simulator::read). Sized once (Simulator::make*), so
// copying them never allocates.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/imu_model.hpp"
#include "sim/mocap_model.hpp"

namespace pab::sim {

// One command per actuated joint, in Simulator::jointNames() order. Which
// field is read depends on sim.actuators.mode.
struct ActuatorCommand {
  Eigen::VectorXd motor_current;  // A, SeriesElastic: amplifier current command
  Eigen::VectorXd joint_torque;   // N m, IdealTorque / JointTorque (clamped at the URDF effort): joint torque
};

// What the robot's own sensors report.
struct SensorReadings {
  double time = 0.0;                  // s
  Eigen::VectorXd motor_position;     // rad at the rotor (motor encoder, quantised)
  Eigen::VectorXd motor_velocity;     // rad/s at the rotor (encoder difference over one step)
  Eigen::VectorXd joint_position;     // rad (joint absolute encoder, quantised)
  Eigen::VectorXd spring_deflection;  // rad, gear output minus joint (quantised)
  Eigen::VectorXd motor_current;      // A, the current actually applied (after the limit)
  ImuReading imu;                     // at the URDF frame sim.imu.frame
  Eigen::Array<bool, Eigen::Dynamic, 1> contact_switch;  // per foot, Simulator::footNames()
  bool mocap_new_packet = false;      // latest_mocap arrived during this step
  MocapPacket mocap;                  // latest delivered packet
};

// The simulator's exact state, for logging, tests and the oracle estimator.
// q and v follow the project convention (lib/common/signals.hpp): q = [p, quat wxyz, joints],
// v = [linear velocity of the base origin (world), angular velocity (world), joints].
struct GroundTruth {
  double time = 0.0;
  Eigen::VectorXd q;                  // nq = 7 + joints
  Eigen::VectorXd v;                  // nv = 6 + joints
  Eigen::VectorXd joint_torque;       // N m applied to each actuated joint (spring or torque; 0 on a damped ankle)
  Eigen::VectorXd motor_position;     // rad, gear output angle (SeriesElastic)
  Eigen::VectorXd motor_velocity;     // rad/s
  Eigen::VectorXd ankle_angles;       // rad, [pitch, roll] per passive ankle
  Eigen::VectorXd ankle_rates;        // rad/s
  Eigen::Matrix3Xd foot_position;     // m, world, foot frame origin per foot
  Eigen::Matrix3Xd contact_force;     // N, world, total ground force on each foot
  Eigen::Vector3d other_contact_force = Eigen::Vector3d::Zero();  // N, world, on non-foot boxes (a fall)
  int contact_points = 0;             // contact joints ODE had in the last step
  Eigen::Vector3d base_acceleration = Eigen::Vector3d::Zero();  // m/s^2, base origin, over the last step
  // The whole robot (simulated masses, model mismatch included), world frame.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();               // m
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();  // N m s, about the CoM (centroidal)
};

}  // namespace pab::sim
