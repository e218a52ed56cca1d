#include "backends/sim_backend.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "config/did_you_mean.hpp"
#include "model/kinematics.hpp"
#include "sim/random_stream.hpp"

namespace pab::runner {
namespace {

int footIndex(const sim::Simulator& sim, const std::string& name) {
  const auto& feet = sim.footNames();
  for (std::size_t i = 0; i < feet.size(); ++i)
    if (feet[i] == name) return static_cast<int>(i);
  throw std::invalid_argument("sim backend: foot '" + name + "' is not one of the simulator's feet (the links with a "
                              "<collision> box: " + config::joinNames(feet) + ")");
}

}  // namespace

SimBackend::SimBackend(const std::string& urdf_path, const SimBackendParams& params)
    : SimBackend(sim::loadRobotDescription(urdf_path, params.sim.ankles, params.sim.model_mismatch), params) {}

SimBackend::SimBackend(sim::RobotDescription description, const SimBackendParams& params)
    : params_(params),
      sim_(std::move(description), params.sim),
      servo_(std::vector<control::JointServoParams>(static_cast<std::size_t>(sim_.jointCount()), params.servo)),
      actuator_(sim_.makeCommand()),
      sim_truth_(sim_.makeGroundTruth()) {
  command_.resize(sim_.jointCount());
  truth_.resize(sim_.jointCount());
  for (std::size_t s = 0; s < 2; ++s) foot_index_[s] = footIndex(sim_, params.feet[s]);
  refreshTruth();
}

BasePush releasePush(double impulse, double duration, double release_time, std::uint64_t seed) {
  BasePush push;
  if (!(impulse > 0.0)) return push;
  // std::uniform_real_distribution is implementation-defined: the same push
  // per seed with one standard library only (sim/random_stream.hpp).
  std::mt19937_64 rng(sim::deriveSeed(seed, sim::kReleasePushStream));
  const double direction = std::uniform_real_distribution<double>(0.0, 2.0 * std::numbers::pi)(rng);
  const double magnitude = std::uniform_real_distribution<double>(0.0, impulse)(rng);
  push.force = magnitude / duration * Eigen::Vector2d(std::cos(direction), std::sin(direction));
  push.start = release_time;
  push.duration = duration;
  return push;
}

bool SimBackend::baseHeld() const { return params_.spring.enabled && sim_.time() < params_.spring.release_time; }

SensorData SimBackend::makeSensorData() const {
  SensorData s;
  s.resize(sim_.jointCount(), sim_.ledNames().size());
  return s;
}

void SimBackend::place(const model::Model& model, const Eigen::VectorXd& q) {
  // Level soles: R_shank_foot = R_y(pitch) R_x(roll) (sim/ode_robot.hpp) must
  // undo the shank's world rotation.
  model::Data data(model);
  model::forwardKinematics(model, data, q);
  const sim::RobotDescription& d = sim_.description();
  Eigen::VectorXd ankles = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(sim_.ankleNames().size()));
  for (std::size_t a = 0; a < sim_.ankleNames().size(); ++a) {
    const sim::JointSpec& joint = d.joints[static_cast<std::size_t>(d.findJoint(sim_.ankleNames()[a]))];
    const std::string& shank = d.bodies[static_cast<std::size_t>(joint.parent_body)].name;
    const Eigen::Matrix3d R = model::frameRotation(data, model.frameIndex(shank)).transpose();
    ankles[2 * static_cast<Eigen::Index>(a)] = std::atan2(-R(2, 0), R(0, 0));     // pitch
    ankles[2 * static_cast<Eigen::Index>(a) + 1] = std::atan2(-R(1, 2), R(1, 1));  // roll
  }
  sim_.setState(q, Eigen::VectorXd::Zero(sim_.nv()), ankles, Eigen::VectorXd::Zero(ankles.size()));
  anchor_ = q.head<2>();
  refreshTruth();
}

void SimBackend::read(SensorData& s) {
  const sim::SensorReadings& r = sim_.sensors();
  const double N = params_.servo.actuator.gear_ratio;
  s.time = r.time;
  s.motor_position = r.motor_position / N;
  s.motor_velocity = r.motor_velocity / N;
  s.joint_position = r.joint_position;
  s.spring_deflection = r.spring_deflection;
  s.imu.angular_velocity = r.imu.angular_velocity;
  s.imu.linear_acceleration = r.imu.specific_force;
  for (std::size_t f = 0; f < 2; ++f) s.foot_contact[f] = r.contact_switch(foot_index_[f]);
  if (r.mocap.sequence > 0) {
    for (std::size_t i = 0; i < s.leds.size(); ++i) {
      const auto c = static_cast<Eigen::Index>(i);
      s.leds[i].visible = r.mocap.visible(c);
      s.leds[i].position = r.mocap.positions.col(c);
    }
    s.mocap_time = r.mocap.capture_time;
  }
}

void SimBackend::write(const JointCommand& command) {
  command_.q_desired = command.q_desired;
  command_.qdot_desired = command.qdot_desired;
  command_.tau_feedforward = command.tau_feedforward;
}

void SimBackend::advance() {
  const sim::SensorReadings& r = sim_.sensors();
  if (params_.sim.actuators.mode == sim::ActuatorParams::Mode::SeriesElastic) {
    servo_.update(command_.q_desired, command_.qdot_desired, command_.tau_feedforward, r.motor_position,
                  r.motor_velocity, actuator_.motor_current);
  } else {
    // Torque actuators (a humanoid's joint_torque, or ideal_torque in tests):
    // the same PD, on the joint encoder, plus the feed-forward, as joint torque.
    const control::ServoGains& g = params_.servo.gains;
    for (int j = 0; j < sim_.jointCount(); ++j) {
      actuator_.joint_torque[j] =
          command_.tau_feedforward[j] + g.kpOf(j) * (command_.q_desired[j] - r.joint_position[j]) +
          g.kdOf(j) * (command_.qdot_desired[j] - r.motor_velocity[j] / params_.servo.actuator.gear_ratio);
    }
  }
  spring_force_.setZero();
  if (baseHeld()) {
    spring_force_.head<2>() = params_.spring.stiffness * (anchor_ - sim_truth_.q.head<2>()) -
                              params_.spring.damping * sim_truth_.v.head<2>();
  }
  // The push covers the steps that start in [start, start + duration), by
  // half a step either way so rounding in the clock cannot add or drop one.
  const BasePush& push = params_.push;
  const double half_step = 0.5 * sim_.timeStep();
  if (sim_.time() >= push.start - half_step && sim_.time() < push.start + push.duration - half_step)
    spring_force_.head<2>() += push.force;
  sim_.setBaseForce(spring_force_);
  sim_.step(actuator_);
  refreshTruth();
}

void SimBackend::refreshTruth() {
  sim_.groundTruth(sim_truth_);
  truth_.q = sim_truth_.q;
  truth_.v = sim_truth_.v;
}

}  // namespace pab::runner
