#pragma once
// The simulated robot: ODE rigid bodies from the controller's URDF (plus
// sim.model_mismatch), passive spring-loaded or damped ankles, series-elastic
// or torque actuators, foot contacts with contact switches, and the robot's
// sensors.
//
// One step (Simulator::step), in order:
//   1. latch the actuator command on servo ticks (sim.actuators.servo_rate)
//   2. actuators: motor dynamics advanced, spring torque applied to each hinge
//      (or the commanded joint torque, clamped at the URDF effort in
//      joint_torque mode; none on a damped ankle), plus URDF joint damping;
//      ankle springs
//   3. collide the foot boxes with the ground, one contact joint per point
//   4. ODE world step (QuickStep or the direct solver)
//   5. contact forces from joint feedback, contact switches, sensors
// Nothing is allocated by step() after construction (ODE's own step memory is
// reserved once; see tests/unit/sim/allocation_test.cpp).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "common/signals.hpp"
#include "sim/robot_description.hpp"
#include "sim/signals.hpp"
#include "sim/sim_params.hpp"

namespace pab::sim {

class Simulator {
 public:
  // Throws pab::InputError for a bad URDF or names the URDF lacks, and
  // std::invalid_argument for inconsistent parameters (SimParams::validate).
  Simulator(const std::string& urdf_path, const SimParams& params);
  Simulator(RobotDescription description, const SimParams& params);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Sizes and names.
  int jointCount() const;                             // actuated joints
  int nq() const { return 7 + jointCount(); }
  int nv() const { return 6 + jointCount(); }
  const std::vector<std::string>& jointNames() const;  // command and reading order
  const std::vector<std::string>& footNames() const;   // links with contact boxes
  const std::vector<std::string>& ledNames() const;    // MoCap LED frames, column order
  const std::vector<std::string>& ankleNames() const;  // passive ankle joints (universal joints)
  // Damped ankles (sim.ankles.mode damped): actuated joints without actuator,
  // in jointNames() order.
  const std::vector<std::string>& dampedJointNames() const;
  const RobotDescription& description() const;
  const SimParams& params() const;
  double time() const;
  double timeStep() const;

  // Buffers of the right sizes (allocate once, reuse every step).
  ActuatorCommand makeCommand() const;
  sim::GroundTruth makeGroundTruth() const;

  // Puts the robot in state (q, v) (project convention), time unchanged. The
  // motors are placed at the joints with relaxed springs; the ankles at the
  // given [pitch, roll] per ankle and rates (empty: zero, the foot aligned
  // with the shank as in the controller model).
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                const Eigen::VectorXd& ankle_angles = Eigen::VectorXd(),
                const Eigen::VectorXd& ankle_rates = Eigen::VectorXd());
  // Motor (gear output) angles and rates, e.g. pre-deflected springs.
  void setMotorState(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity);

  void step(const ActuatorCommand& command);

  // External world force on the base's centre of mass, N, applied in every
  // following step until changed (a hand or a test rig holding the robot;
  // zero by default).
  void setBaseForce(const Eigen::Vector3d& force);

  const SensorReadings& sensors() const;
  // The same in the project-wide structs of common/signals.hpp (sized by their
  // resize(jointCount(), ledNames().size())): motor angles joint-side (rotor /
  // gear ratio), contact switches in sim.foot_order (default right, left).
  void read(SensorData& out) const;
  void read(pab::GroundTruth& out) const;
  void groundTruth(sim::GroundTruth& out) const;  // fills a makeGroundTruth() buffer
  sim::GroundTruth groundTruth() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pab::sim
