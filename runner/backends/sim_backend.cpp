#include "backends/sim_backend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/input_error.hpp"
#include "control/fall_detector.hpp"
#include "control/step_metrics.hpp"
#include "control/walking_controller.hpp"
#include "estimation/estimator.hpp"
#include "experiment.hpp"
#include "model/kinematics.hpp"
#include "model/urdf_loader.hpp"
#include "robot_config.hpp"

namespace pab::runner {
namespace {

int footIndex(const sim::Simulator& sim, const std::string& name) {
  const auto& feet = sim.footNames();
  for (std::size_t i = 0; i < feet.size(); ++i)
    if (feet[i] == name) return static_cast<int>(i);
  throw std::invalid_argument("sim backend: foot '" + name + "' has no contact box in the URDF");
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
    // Ideal torque actuators (tests): the same PD on the joint encoder.
    for (int j = 0; j < sim_.jointCount(); ++j) {
      const control::ServoGains& g = params_.servo.gains;
      actuator_.joint_torque[j] = command_.tau_feedforward[j] + g.kp * (command_.q_desired[j] - r.joint_position[j]) +
                                  g.kd * (command_.qdot_desired[j] - r.motor_velocity[j] / params_.servo.actuator.gear_ratio);
    }
  }
  spring_force_.setZero();
  if (baseHeld()) {
    spring_force_.head<2>() = params_.spring.stiffness * (anchor_ - sim_truth_.q.head<2>()) -
                              params_.spring.damping * sim_truth_.v.head<2>();
  }
  sim_.setBaseForce(spring_force_);
  sim_.step(actuator_);
  refreshTruth();
}

void SimBackend::refreshTruth() {
  sim_.groundTruth(sim_truth_);
  truth_.q = sim_truth_.q;
  truth_.v = sim_truth_.v;
}

// ---------------------------------------------------------------------------
// Backend `sim`: the closed loop, one log row per step.

namespace {

estimation::EstimatorMode estimatorMode(SimEstimator e) {
  switch (e) {
    case SimEstimator::kinematics: return estimation::EstimatorMode::Kinematics;
    case SimEstimator::mocap: return estimation::EstimatorMode::Mocap;
    case SimEstimator::oracle: return estimation::EstimatorMode::Oracle;
  }
  return estimation::EstimatorMode::Oracle;
}

// s, generous upper bound of one step (facts' script: 0.40 s) for the time limit.
constexpr double kStepTimeBound = 0.5;

}  // namespace

struct SimStepBackend::Setup {
  Experiment experiment;
  LoadedRobot robot;
  control::WalkingControllerParams controller;
  SimBackendParams sim;
};

SimStepBackend::SimStepBackend(const Experiment& experiment) : setup_(std::make_unique<Setup>()) {
  Setup& s = *setup_;
  s.experiment = experiment;
  s.robot = loadRobot(experiment.robot, SourceLocation{});
  // Controller data per robot: only Mercury's exists in code so far (robot.yaml
  // does not carry gains, start posture and limits yet).
  if (s.robot.config.name != "mercury")
    throw InputError(SourceLocation{}, "backend sim: no controller parameters for robot '" + s.robot.config.name +
                                           "' (only mercury so far)");
  s.controller = control::mercuryWalkingControllerParams();
  s.controller.planner = experiment.planner;
  s.controller.swing_adjustment.enabled = experiment.sim.swing_adjustment;
  const RobotTiming& timing = s.robot.config.timing;
  control::StartupParams& startup = s.controller.state_machine.startup;
  startup.joint_init_duration = timing.init_duration;
  startup.lift_up_duration = timing.lift_duration;
  startup.release_time = timing.release_time;
  control::WalkParams& walk = s.controller.state_machine.walk;
  walk.double_support_duration = timing.double_support;
  walk.liftoff_transition_duration = timing.transition;
  walk.touchdown_transition_duration = timing.transition;
  walk.swing_duration = timing.swing;
  s.sim.sim.joint_order = s.robot.config.actuated_joints;
  s.sim.sim.world.time_step = 1.0 / timing.control_rate;
  s.sim.spring.release_time = timing.release_time;
  if (s.robot.config.feet.size() == 2) s.sim.feet = {s.robot.config.feet[0], s.robot.config.feet[1]};
}

SimStepBackend::~SimStepBackend() = default;

std::vector<LogColumn> SimStepBackend::columns() const {
  return {{"seed", "", "seed of this row"},
          {"step", "", "completed step, 1, 2, ..."},
          {"t", "s", "touch-down time"},
          {"swing", "", "swing leg: 0 right, 1 left"},
          {"planned_x", "m", "planner's landing location x (world)"},
          {"planned_y", "m", "planner's landing location y"},
          {"foot_x", "m", "actual swing foot x at touch-down (ground truth)"},
          {"foot_y", "m", "actual swing foot y at touch-down"},
          {"landing_error", "m", "|planned - actual| in x-y"},
          {"com_x", "m", "base (the planner's CoM) x at the switch, ground truth"},
          {"com_y", "m", "base y at the switch"},
          {"com_vx", "m/s", "base x velocity at the switch"},
          {"com_vy", "m/s", "base y velocity at the switch"},
          {"est_com_vy", "m/s", "estimated base y velocity at the switch"},
          {"predicted_vy", "m/s", "planner's mid-swing prediction of the switch y velocity"}};
}

Metrics SimStepBackend::run(LogSink& log, const RunControl& control) {
  const Setup& s = *setup_;
  const Experiment& e = s.experiment;
  model::ModelOptions options;
  options.jointOrder = s.robot.config.actuated_joints;
  const sim::ActuatorParams& act = s.sim.sim.actuators;
  for (const std::string& j : options.jointOrder)
    options.rotorInertia[j] = act.rotor_inertia * act.gear_ratio * act.gear_ratio;  // reflected (Eq. 9: A + rotor)
  const model::Model model = model::buildModel(s.robot.urdf_text, s.robot.urdf_path, options);

  const std::uint64_t total = static_cast<std::uint64_t>(e.steps) * static_cast<std::uint64_t>(e.seeds);
  std::uint64_t done = 0;
  int survived = 0, min_steps = std::numeric_limits<int>::max(), seeds_run = 0;
  double max_ydot = 0.0, max_y = 0.0, max_step = 0.0, worst_median = 0.0, max_landing = 0.0, cadence = 0.0;
  double first_fall_time = -1.0, first_fall_step = -1.0;
  long qp_failures = 0;
  std::vector<double> row(columns().size());
  for (int k = 0; k < e.seeds && !control.stopRequested(); ++k) {
    SimBackendParams sp = s.sim;
    sp.sim.seed = e.seed + static_cast<std::uint64_t>(k);
    SimBackend backend(sim::parseRobotDescription(s.robot.urdf_text, s.robot.urdf_path, sp.sim.ankles,
                                                  sp.sim.model_mismatch),
                       sp);
    estimation::EstimatorParams ep;
    ep.kinematics.actuated_joints = s.robot.config.actuated_joints;
    ep.kinematics.foot_frames = {sp.feet[0], sp.feet[1]};
    ep.kinematics.ground_height = s.controller.foot_frame_height;
    auto estimator = estimation::makeEstimator(estimatorMode(e.sim.estimator), model, ep, backend.groundTruth());
    control::WalkingController controller(model, s.controller, *estimator);
    backend.place(model, controller.startConfiguration());
    SensorData sensors = backend.makeSensorData();
    control::FallDetector fall;
    control::StepMetrics metrics;
    const double until = s.controller.state_machine.startup.release_time + kStepTimeBound * e.steps;
    while (backend.simulator().time() < until && !control.stopRequested()) {
      backend.read(sensors);
      backend.write(controller.update(sensors));
      backend.advance();
      const sim::GroundTruth& truth = backend.simTruth();
      if (controller.stepCompleted()) {
        const control::StepRecord& r = controller.lastStep();
        metrics.add(r, truth.foot_position.col(backend.footColumn(control::index(r.swing))), truth.q.head<2>(),
                    truth.v.head<2>());
        const control::StepSample& m = metrics.samples().back();
        if (k < e.log.seeds) {
          row = {static_cast<double>(e.seed) + k, static_cast<double>(r.step), r.time,
                 static_cast<double>(control::index(r.swing)), r.planned_landing.x(), r.planned_landing.y(),
                 m.actual_foot.x(), m.actual_foot.y(), m.landing_error, m.actual_com_position.x(),
                 m.actual_com_position.y(), m.actual_com_velocity.x(), m.actual_com_velocity.y(), r.com_velocity.y(),
                 r.predicted_com_velocity.y()};
          log.row(row);
        }
        if (static_cast<int>(metrics.samples().size()) > e.sim.skip_steps) {
          max_y = std::max(max_y, std::abs(m.actual_com_position.y() - controller.plannerParams().target.y()));
          max_step = std::max({max_step, std::abs(m.actual_foot.x() - m.actual_com_position.x()),
                               std::abs(m.actual_foot.y() - m.actual_com_position.y())});
        }
        if (control.progress) control.progress(++done, total);
      }
      if (fall.check(truth.q, backend.simulator().time(), controller.phase().steps)) break;
      if (controller.phase().steps >= e.steps) break;
    }
    ++seeds_run;
    const control::StepSummary summary = metrics.summarize(e.sim.skip_steps);
    const int steps = static_cast<int>(controller.phase().steps);
    min_steps = std::min(min_steps, steps);
    if (!fall.status().fallen && steps >= e.steps) ++survived;
    if (fall.status().fallen && first_fall_time < 0.0) {
      first_fall_time = fall.status().time;
      first_fall_step = static_cast<double>(fall.status().step);
    }
    max_ydot = std::max(max_ydot, summary.max_lateral_velocity);
    worst_median = std::max(worst_median, summary.median_landing_error);
    max_landing = std::max(max_landing, summary.max_landing_error);
    cadence += summary.cadence;
    qp_failures += controller.qpCounts().qp_failed + controller.qpCounts().bad_input +
                   controller.qpCounts().singular_contact;
  }
  Metrics m;
  m.set("seeds_run", seeds_run);
  m.set("min_steps_completed", seeds_run > 0 ? min_steps : 0);
  m.set("survival_rate", seeds_run > 0 ? static_cast<double>(survived) / seeds_run : 0.0);
  m.set("max_abs_ydot", max_ydot);
  m.set("max_abs_y", max_y);
  m.set("max_step", max_step);
  m.set("median_landing_error", worst_median);
  m.set("max_landing_error", max_landing);
  m.set("cadence", seeds_run > 0 ? cadence / seeds_run : 0.0);
  m.set("wbdc_failures", static_cast<double>(qp_failures));
  m.set("first_fall_step", first_fall_step);
  m.set("first_fall_time", first_fall_time);
  return m;
}

}  // namespace pab::runner
