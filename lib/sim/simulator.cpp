#include "sim/simulator.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim/encoder_model.hpp"
#include "sim/ground_contact.hpp"
#include "sim/imu_model.hpp"
#include "sim/mocap_model.hpp"
#include "sim/ode_robot.hpp"
#include "sim/sea_actuator.hpp"

namespace pab::sim {
namespace {

const SimParams& validated(const SimParams& params) {
  params.validateOrThrow();
  return params;
}

int requireFrame(const RobotDescription& description, const std::string& name, const char* what) {
  const int frame = description.findFrame(name);
  if (frame < 0)
    throw std::invalid_argument(std::string(what) + " names frame '" + name + "', which the URDF does not have");
  return frame;
}

// Command order: sim.joint_order, or every revolute joint in tree order.
std::vector<int> actuatedJoints(const RobotDescription& description, const std::vector<std::string>& order) {
  std::vector<int> out;
  if (order.empty()) {
    for (std::size_t j = 0; j < description.joints.size(); ++j)
      if (description.joints[j].kind == JointKind::Revolute) out.push_back(static_cast<int>(j));
    return out;
  }
  for (const std::string& name : order) {
    const int j = description.findJoint(name);
    if (j < 0 || description.joints[j].kind != JointKind::Revolute)
      throw std::invalid_argument("sim.joint_order names '" + name + "', which is not a revolute joint of the URDF");
    if (std::find(out.begin(), out.end(), j) != out.end())
      throw std::invalid_argument("sim.joint_order names '" + name + "' twice");
    out.push_back(j);
  }
  for (std::size_t j = 0; j < description.joints.size(); ++j)
    if (description.joints[j].kind == JointKind::Revolute && std::find(out.begin(), out.end(), j) == out.end())
      throw std::invalid_argument("sim.joint_order lacks joint '" + description.joints[j].name + "'");
  return out;
}

std::vector<std::string> ledFrames(const RobotDescription& description, const std::string& pattern) {
  std::vector<std::string> out;
  for (const FrameSpec& frame : description.frames)
    if (frame.name.find(pattern) != std::string::npos) out.push_back(frame.name);
  std::sort(out.begin(), out.end());  // stable column order, independent of the tree walk
  return out;
}

// Per command slot: 1 for a damped ankle (sim.ankles.mode damped), which gets
// no actuator. Each named joint must be one of the actuated revolute joints.
std::vector<char> dampedSlots(const RobotDescription& description, const std::vector<int>& actuated,
                              const AnkleParams& ankles) {
  std::vector<char> out(actuated.size(), 0);
  if (ankles.mode != AnkleParams::Mode::Damped) return out;
  for (const std::string& name : ankles.joints) {
    const int j = description.findJoint(name);
    const auto slot = std::find(actuated.begin(), actuated.end(), j);
    if (j < 0 || slot == actuated.end())
      throw std::invalid_argument("sim.ankles.joints names '" + name +
                                  "', which is not one of the actuated revolute joints (sim.ankles.mode damped)");
    out[static_cast<std::size_t>(slot - actuated.begin())] = 1;
  }
  return out;
}

// Per command slot: the URDF <limit effort> (N m) the JointTorque mode clamps
// at; every actuated joint but a damped one needs one.
Eigen::VectorXd effortLimits(const RobotDescription& description, const std::vector<int>& actuated,
                             const std::vector<char>& damped, const ActuatorParams& actuators) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(actuated.size()));
  for (std::size_t k = 0; k < actuated.size(); ++k) {
    const JointSpec& joint = description.joints[static_cast<std::size_t>(actuated[k])];
    out(static_cast<Eigen::Index>(k)) = joint.effort;
    if (actuators.mode == ActuatorParams::Mode::JointTorque && !damped[k] && !(joint.effort > 0.0))
      throw std::invalid_argument(
          "sim.actuators.mode joint_torque clamps each joint at its URDF effort limit, but joint '" + joint.name +
          "' has none (<limit effort> > 0 N m)");
  }
  return out;
}

RobotDescription withExtraBoxes(RobotDescription description, const SimParams& params) {
  description.addExtraBoxes(params.contact.extra_boxes);
  return description;
}

}  // namespace

struct Simulator::Impl {
  Impl(RobotDescription description_in, const SimParams& params_in)
      : params(validated(params_in)),
        description(std::move(description_in)),
        actuated(actuatedJoints(description, params.joint_order)),
        damped(dampedSlots(description, actuated, params.ankles)),
        effort_limit(effortLimits(description, actuated, damped, params.actuators)),
        robot(description, params.world, actuated),
        contact(robot, params.contact, params.world.time_step, params.foot_order, params.terrain.get()),
        sea(params.actuators, params.world.time_step),
        motor_encoder(params.encoders.motor_counts_per_rev),
        joint_encoder(params.encoders.joint_counts_per_rev),
        deflection_encoder(params.encoders.deflection_counts_per_rev),
        imu(params.imu, params.world.time_step, params.seed),
        imu_frame(requireFrame(description, params.imu.frame, "sim.imu.frame")),
        led_names(params.mocap.leds.empty() ? ledFrames(description, params.mocap.led_name_pattern)
                                            : params.mocap.leds),
        mocap(params.mocap, led_names, params.world.time_step, params.seed) {
    const int nj = robot.jointCount();
    for (int j : actuated) joint_names.push_back(description.joints[j].name);
    for (std::size_t k = 0; k < actuated.size(); ++k)
      if (damped[k]) damped_names.push_back(joint_names[k]);
    for (const JointSpec& joint : description.joints)
      if (joint.kind == JointKind::PassiveAnkle) ankle_names.push_back(joint.name);
    for (int a = 0; a < robot.ankleCount(); ++a)
      robot.setAnkleLimits(a, params.ankles.pitch_limit, params.ankles.roll_limit);
    foot_names = contact.footLinks();
    for (const std::string& foot : foot_names) foot_frames.push_back(requireFrame(description, foot, "foot"));
    for (const std::string& led : led_names) led_frames.push_back(requireFrame(description, led, "LED"));

    motors.assign(static_cast<std::size_t>(nj), SeaState{});
    latched_current = Eigen::VectorXd::Zero(nj);
    applied_torque = Eigen::VectorXd::Zero(nj);
    previous_rotor = Eigen::VectorXd::Zero(nj);
    led_positions = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(led_names.size()));

    readings.motor_position = readings.motor_velocity = readings.joint_position =
        readings.spring_deflection = readings.motor_current = Eigen::VectorXd::Zero(nj);
    readings.contact_switch = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(contact.footCount(), false);
    readings.mocap = mocap.latest();

    // Start at q = 0, standing still in the air where it was built.
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7 + nj);
    q0(3) = 1.0;
    setState(q0, Eigen::VectorXd::Zero(6 + nj), Eigen::VectorXd(), Eigen::VectorXd());
  }

  bool seriesElastic() const { return params.actuators.mode == ActuatorParams::Mode::SeriesElastic; }
  // The joint's own SEA: series-elastic mode, and not a damped ankle.
  bool hasSea(int joint) const { return seriesElastic() && !damped[static_cast<std::size_t>(joint)]; }
  double h() const { return params.world.time_step; }

  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& ankle_angles,
                const Eigen::VectorXd& ankle_rates) {
    robot.setState(q, v, ankle_angles, ankle_rates);
    for (int j = 0; j < robot.jointCount(); ++j) motors[j] = SeaState{q(7 + j), v(6 + j)};
    resetSensorHistory();
  }

  void resetSensorHistory() {
    imu_velocity_before = robot.frameVelocity(imu_frame);
    base_velocity_before = robot.frameVelocity(0);
    for (int j = 0; j < robot.jointCount(); ++j) previous_rotor(j) = motor_encoder(rotorAngle(j));
    updateSensors(false);
  }

  double rotorAngle(int joint) const {
    const double output = hasSea(joint) ? motors[joint].position : robot.jointAngle(joint);
    return output * params.actuators.gear_ratio;
  }

  // The actuator's torque on joint j this step (N m), URDF damping aside.
  double actuatorTorque(int j, const ActuatorCommand& command, double q, double qdot) {
    if (damped[static_cast<std::size_t>(j)]) return 0.0;  // no actuator: its command is dropped
    switch (params.actuators.mode) {
      case ActuatorParams::Mode::SeriesElastic: return sea.step(motors[j], latched_current(j), q, qdot);
      case ActuatorParams::Mode::JointTorque:
        return std::clamp(command.joint_torque(j), -effort_limit(j), effort_limit(j));
      case ActuatorParams::Mode::IdealTorque: break;
    }
    return command.joint_torque(j);
  }

  void applyActuators(const ActuatorCommand& command) {
    const int nj = robot.jointCount();
    if (seriesElastic()) {
      if (command.motor_current.size() != nj)
        throw std::invalid_argument("Simulator::step: motor_current needs one entry per joint");
      if (time >= next_servo_time - 1e-9 * h()) {  // the servo samples the command on its tick
        for (int j = 0; j < nj; ++j)
          latched_current(j) = hasSea(j) ? sea.limitCurrent(command.motor_current(j)) : 0.0;
        ++servo_ticks;
        next_servo_time = static_cast<double>(servo_ticks) / params.actuators.servo_rate;
      }
    } else if (command.joint_torque.size() != nj) {
      throw std::invalid_argument("Simulator::step: joint_torque needs one entry per joint");
    }
    for (int j = 0; j < nj; ++j) {
      const double q = robot.jointAngle(j), qdot = robot.jointRate(j);
      const double drive = actuatorTorque(j, command, q, qdot);
      applied_torque(j) = drive;
      // A damped ankle's optional centring spring (AnkleParams::damped_stiffness).
      const double spring = damped[static_cast<std::size_t>(j)] ? params.ankles.damped_stiffness * q : 0.0;
      robot.addJointTorque(j, drive - robot.jointDamping(j) * qdot - spring);
    }
    const AnkleParams& ankle = params.ankles;
    for (int a = 0; a < robot.ankleCount(); ++a) {
      const double pitch = -ankle.stiffness * (robot.anklePitch(a) - ankle.pitch_rest) -
                           ankle.damping * robot.anklePitchRate(a);
      const double roll = -ankle.stiffness * (robot.ankleRoll(a) - ankle.roll_rest) -
                          ankle.damping * robot.ankleRollRate(a);
      robot.addAnkleTorques(a, pitch, roll);
    }
  }

  void step(const ActuatorCommand& command) {
    applyActuators(command);
    if (!base_force.isZero()) dBodyAddForce(robot.body(0), base_force.x(), base_force.y(), base_force.z());
    contact.collide();
    robot.step(h());
    contact.collect();
    ++steps;
    time = static_cast<double>(steps) * h();  // no drift from summing h
    updateSensors(true);
  }

  void updateSensors(bool stepped) {
    readings.time = time;
    const int nj = robot.jointCount();
    for (int j = 0; j < nj; ++j) {
      const double rotor = motor_encoder(rotorAngle(j));
      readings.motor_velocity(j) = stepped ? (rotor - previous_rotor(j)) / h() : 0.0;
      readings.motor_position(j) = previous_rotor(j) = rotor;
      const double q = robot.jointAngle(j);
      readings.joint_position(j) = joint_encoder(q);
      readings.spring_deflection(j) = hasSea(j) ? deflection_encoder(motors[j].position - q) : 0.0;
      readings.motor_current(j) = hasSea(j) ? latched_current(j) : 0.0;
    }

    // IMU: acceleration of its point over the step, specific force a - g, in its frame.
    const Eigen::Isometry3d imu_pose = robot.framePose(imu_frame);
    const Eigen::Vector3d imu_velocity = robot.frameVelocity(imu_frame);
    const Eigen::Vector3d acceleration =
        stepped ? Eigen::Vector3d((imu_velocity - imu_velocity_before) / h()) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d gravity(0.0, 0.0, -params.world.gravity);
    const Eigen::Matrix3d to_imu = imu_pose.linear().transpose();
    const Eigen::Vector3d omega = robot.bodyAngularVelocity(description.frames[imu_frame].body);
    if (stepped) {
      readings.imu = imu.sample(to_imu * omega, to_imu * (acceleration - gravity));
    } else {
      readings.imu.angular_velocity = to_imu * omega;
      readings.imu.specific_force = to_imu * (-gravity);  // at rest until the first step
    }
    imu_velocity_before = imu_velocity;
    const Eigen::Vector3d base_velocity = robot.frameVelocity(0);
    base_acceleration = stepped ? Eigen::Vector3d((base_velocity - base_velocity_before) / h())
                                : Eigen::Vector3d::Zero();
    base_velocity_before = base_velocity;

    for (int foot = 0; foot < contact.footCount(); ++foot) readings.contact_switch(foot) = contact.switchClosed(foot);

    if (stepped && mocap.captureDue(time)) {
      for (std::size_t led = 0; led < led_frames.size(); ++led)
        led_positions.col(static_cast<Eigen::Index>(led)) = robot.framePose(led_frames[led]).translation();
      mocap.captureAt(time, led_positions);
    }
    readings.mocap_new_packet = stepped && mocap.deliver(time);
    if (readings.mocap_new_packet) readings.mocap = mocap.latest();
  }

  void groundTruth(GroundTruth& out) const {
    out.time = time;
    robot.readState(out.q, out.v);
    out.joint_torque = applied_torque;
    for (int j = 0; j < robot.jointCount(); ++j) {
      out.motor_position(j) = hasSea(j) ? motors[j].position : robot.jointAngle(j);
      out.motor_velocity(j) = hasSea(j) ? motors[j].velocity : robot.jointRate(j);
    }
    robot.readAnkles(out.ankle_angles, out.ankle_rates);
    for (std::size_t foot = 0; foot < foot_frames.size(); ++foot)
      out.foot_position.col(static_cast<Eigen::Index>(foot)) = robot.framePose(foot_frames[foot]).translation();
    out.contact_force = contact.footForces();
    out.contact_points = contact.activePoints();
    out.other_contact_force = contact.otherForce();
    out.base_acceleration = base_acceleration;
    robot.centroidalState(out.com, out.com_velocity, out.angular_momentum);
  }

  SimParams params;
  RobotDescription description;
  std::vector<int> actuated;
  std::vector<char> damped;      // per command slot: a damped ankle, no actuator
  Eigen::VectorXd effort_limit;  // N m per command slot, URDF <limit effort>
  OdeRobot robot;
  GroundContact contact;
  SeaActuator sea;
  Quantizer motor_encoder, joint_encoder, deflection_encoder;
  ImuModel imu;
  int imu_frame;
  std::vector<std::string> led_names;
  MocapModel mocap;
  std::vector<std::string> joint_names, ankle_names, damped_names, foot_names;
  std::vector<int> foot_frames, led_frames;

  std::vector<SeaState> motors;
  Eigen::VectorXd latched_current, applied_torque, previous_rotor;
  Eigen::Matrix3Xd led_positions;
  Eigen::Vector3d imu_velocity_before = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_velocity_before = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_force = Eigen::Vector3d::Zero();  // N, world, setBaseForce
  SensorReadings readings;
  std::uint64_t steps = 0, servo_ticks = 0;
  double time = 0.0;
  double next_servo_time = 0.0;
};

Simulator::Simulator(const std::string& urdf_path, const SimParams& params)
    : Simulator(loadRobotDescription(urdf_path, validated(params).ankles, params.model_mismatch), params) {}

Simulator::Simulator(RobotDescription description, const SimParams& params)
    : impl_(std::make_unique<Impl>(withExtraBoxes(std::move(description), validated(params)), params)) {}

Simulator::~Simulator() = default;

int Simulator::jointCount() const { return impl_->robot.jointCount(); }
const std::vector<std::string>& Simulator::jointNames() const { return impl_->joint_names; }
const std::vector<std::string>& Simulator::footNames() const { return impl_->foot_names; }
const std::vector<std::string>& Simulator::ledNames() const { return impl_->led_names; }
const std::vector<std::string>& Simulator::ankleNames() const { return impl_->ankle_names; }
const std::vector<std::string>& Simulator::dampedJointNames() const { return impl_->damped_names; }
const RobotDescription& Simulator::description() const { return impl_->description; }
const SimParams& Simulator::params() const { return impl_->params; }
double Simulator::time() const { return impl_->time; }
double Simulator::timeStep() const { return impl_->h(); }

ActuatorCommand Simulator::makeCommand() const {
  ActuatorCommand command;
  command.motor_current = Eigen::VectorXd::Zero(jointCount());
  command.joint_torque = Eigen::VectorXd::Zero(jointCount());
  return command;
}

GroundTruth Simulator::makeGroundTruth() const {
  GroundTruth out;
  const int nj = jointCount();
  const int ankles = static_cast<int>(impl_->ankle_names.size());
  const int feet = static_cast<int>(impl_->foot_names.size());
  out.q = Eigen::VectorXd::Zero(7 + nj);
  out.v = Eigen::VectorXd::Zero(6 + nj);
  out.joint_torque = out.motor_position = out.motor_velocity = Eigen::VectorXd::Zero(nj);
  out.ankle_angles = out.ankle_rates = Eigen::VectorXd::Zero(2 * ankles);
  out.foot_position = out.contact_force = Eigen::Matrix3Xd::Zero(3, feet);
  return out;
}

void Simulator::setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& ankle_angles,
                         const Eigen::VectorXd& ankle_rates) {
  impl_->setState(q, v, ankle_angles, ankle_rates);
}

void Simulator::setMotorState(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity) {
  if (position.size() != jointCount() || velocity.size() != jointCount())
    throw std::invalid_argument("Simulator::setMotorState: one entry per joint");
  for (int j = 0; j < jointCount(); ++j) impl_->motors[j] = SeaState{position(j), velocity(j)};
  impl_->resetSensorHistory();
}

void Simulator::step(const ActuatorCommand& command) { impl_->step(command); }

void Simulator::setBaseForce(const Eigen::Vector3d& force) { impl_->base_force = force; }

const SensorReadings& Simulator::sensors() const { return impl_->readings; }

void Simulator::groundTruth(GroundTruth& out) const { impl_->groundTruth(out); }

void Simulator::read(SensorData& out) const {
  const SensorReadings& s = impl_->readings;
  const double ratio = impl_->params.actuators.gear_ratio;
  if (out.motor_position.size() != jointCount() || out.leds.size() != impl_->led_names.size())
    throw std::invalid_argument("Simulator::read: SensorData needs resize(jointCount(), ledNames().size())");
  out.time = s.time;
  out.motor_position = s.motor_position / ratio;
  out.motor_velocity = s.motor_velocity / ratio;
  out.joint_position = s.joint_position;
  out.spring_deflection = s.spring_deflection;
  out.imu.angular_velocity = s.imu.angular_velocity;
  out.imu.linear_acceleration = s.imu.specific_force;
  for (std::size_t foot = 0; foot < out.foot_contact.size(); ++foot)
    out.foot_contact[foot] = static_cast<Eigen::Index>(foot) < s.contact_switch.size() && s.contact_switch(static_cast<Eigen::Index>(foot));
  for (std::size_t led = 0; led < out.leds.size(); ++led) {
    out.leds[led].position = s.mocap.positions.col(static_cast<Eigen::Index>(led));
    out.leds[led].visible = s.mocap.sequence > 0 && s.mocap.visible(static_cast<Eigen::Index>(led));
  }
  out.mocap_time = s.mocap.sequence > 0 ? s.mocap.capture_time : -1.0;
}

void Simulator::read(pab::GroundTruth& out) const {
  if (out.q.size() != nq() || out.v.size() != nv())
    throw std::invalid_argument("Simulator::read: GroundTruth needs resize(jointCount())");
  impl_->robot.readState(out.q, out.v);
  out.com = impl_->robot.centerOfMass();
}

GroundTruth Simulator::groundTruth() const {
  GroundTruth out = makeGroundTruth();
  impl_->groundTruth(out);
  return out;
}

}  // namespace pab::sim
