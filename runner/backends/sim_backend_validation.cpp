// validateSimExperiment (sim_backend_config.hpp): what backend `sim` needs of
// an experiment and its robot, checked before a run directory exists.
#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "backends/sim_backend.hpp"
#include "backends/unread_sections.hpp"
#include "config/yaml_writer.hpp"
#include "config/did_you_mean.hpp"
#include "control/biped.hpp"
#include "estimation/estimator.hpp"
#include "experiment.hpp"
#include "model/urdf_loader.hpp"
#include "robot_config.hpp"
#include "terrain/octomap_terrain.hpp"

namespace pab::runner {

namespace {

// lib/sim names the robot-file key a problem is about first ("sim.ankles.joints
// names joint ..."): the location of the deepest part of that key path the
// robot file sets ("sim.contact" for a key it leaves out), or nullopt when the
// message names no sim key or the file sets none of its path (the value is
// lib/sim's default: the caller's location, the URDF, says more).
std::optional<SourceLocation> simKeyLocation(const LoadedRobot& robot, const std::string& message) {
  if (!message.starts_with("sim.")) return std::nullopt;
  // Every key the message names, each at its deepest part the files set; a
  // check across keys points at the one the robot's own file sets, if any
  // (not into the parent it extends).
  std::optional<SourceLocation> first;
  for (std::size_t at = 0; (at = message.find("sim.", at)) != std::string::npos; ++at) {
    if (at > 0 && message[at - 1] != ' ' && message[at - 1] != '(') continue;
    std::string key = message.substr(at, message.find_first_of(" :(),", at) - at);
    while (!key.empty() && !robot.origins.contains(key)) {
      const auto dot = key.rfind('.');
      key = dot == std::string::npos ? std::string() : key.substr(0, dot);
    }
    if (key.empty()) continue;
    const SourceLocation where = robot.where(key);
    if (where.file == robot.label) return where;
    if (!first) first = where;
  }
  return first;
}

// The robot file's `sim:` section as lib/sim checks it (sim::SimParams::
// validate: ranges across keys, e.g. switch_open_force < switch_close_force).
// Each problem names its key ("sim.contact.switch_open_force ..."), which is
// where the error points; the time step is 1 / timing.control_rate, so a
// problem with it points there.
void checkSimSection(const LoadedRobot& robot, const SimBackendParams& params) {
  const control::ServoGains& gains = params.servo.gains;
  for (const auto& [key, values] : {std::pair{"kp_joint", &gains.kp_joint}, std::pair{"kd_joint", &gains.kd_joint}}) {
    if (values->empty()) continue;
    const std::string at = std::string("sim.servo.") + key;
    if (params.sim.actuators.mode == sim::ActuatorParams::Mode::SeriesElastic)
      throw InputError(robot.where(at), at + " is for torque actuators (sim.actuators.mode joint_torque); the SEA "
                                             "servo runs one kp / kd on every joint");
    if (values->size() != robot.config.actuated_joints.size())
      throw InputError(robot.where(at), at + " has " + std::to_string(values->size()) + " entries, one per actuated joint (" +
                                             std::to_string(robot.config.actuated_joints.size()) + ") expected");
  }
  const std::vector<std::string> problems = params.sim.validate();
  if (problems.empty()) return;
  const std::string& problem = problems.front();
  if (problem.find("sim.world.time_step") != std::string::npos) {
    // The simulator's time step is no key of a robot file: say it in the
    // file's terms.
    std::string in_file_terms = problem;
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"1/sim.world.time_step", "(timing.control_rate)"},
                                   {"sim.world.time_step", "the time step (1/timing.control_rate)"}})
      for (std::size_t at = in_file_terms.find(from); at != std::string::npos; at = in_file_terms.find(from, at + to.size()))
        in_file_terms.replace(at, from.size(), to);
    std::ostringstream why;
    why << "backend sim steps the simulator at timing.control_rate = " << robot.config.timing.control_rate
        << " Hz (time step " << params.sim.world.time_step << " s), which its parameters do not allow: " << in_file_terms;
    throw InputError(robot.where("timing.control_rate"), why.str());
  }
  throw InputError(simKeyLocation(robot, problem).value_or(robot.where("sim")), "robot file: " + problem);
}

// Each foot carries the simulator's ground contact: a <collision> box.
void checkFootBoxes(const LoadedRobot& robot, const sim::RobotDescription& description) {
  for (std::size_t i = 0; i < robot.config.feet.size(); ++i) {
    const std::string& foot = robot.config.feet[i];
    const bool has_box = std::any_of(description.boxes.begin(), description.boxes.end(),
                                     [&](const sim::CollisionBoxSpec& b) { return b.is_foot && b.link == foot; });
    if (!has_box)
      throw InputError(robot.where("feet[" + std::to_string(i) + "]"),
                       "foot '" + foot + "' has no <collision> box in " + robot.urdf_label +
                           ": backend sim puts the foot's ground contact there");
  }
}

// sim.terrain: bumps whose tile or height is not whole voxels, kind file
// without a file, a file that is not an OctoMap; each at the key at fault (or
// the deepest part of its path the experiment sets).
void checkTerrain(const SimTerrainConfig& terrain, const std::map<std::string, SourceLocation>& origins) {
  const auto where = [&](const std::string& field) {
    return originOf(origins, "sim.terrain." + field, originOf(origins, "sim.terrain", originOf(origins, "sim", {})));
  };
  switch (terrain.kind) {
    case TerrainKind::flat:
      return;
    case TerrainKind::bumps:
      for (const std::string& problem : terrain::problems(terrain.bumps)) {
        const std::string field = problem.substr(0, problem.find(' '));
        throw InputError(where(field), "sim.terrain." + problem);
      }
      return;
    case TerrainKind::file:
      if (terrain.file.empty())
        throw InputError(where("kind"), "sim.terrain.kind file needs sim.terrain.file (a .bt map)");
      (void)terrain::readTerrainFile(terrain.file, where("file"));
      return;
  }
}

// The LIP's sections and the link's, which the closed loop never reads (its
// planner is the robot's planner section). lip.step_period is not compared:
// the loader derives it from the robot's timing.swing and `pab show` and run
// directories write it out, so a recorded experiment run on another robot (or
// swept over timing.swing) would otherwise be refused for a value it never set.
std::vector<UnreadSection> unreadSections(const LoadedRobot&, const Experiment& e) {
  Experiment defaults;
  defaults.lip.step_period = e.lip.step_period;
  return {{"lip", config::toYaml(e.lip, false), config::toYaml(defaults.lip, false)},
          {"noise", config::toYaml(e.noise, false), config::toYaml(defaults.noise, false)},
          {"hardware", config::toYaml(e.hardware, false), config::toYaml(defaults.hardware, false)}};
}

}  // namespace

// The robot file's controller section drives joints and feet by name: they
// have to be the robot's actuated joints and feet, and every per-joint vector
// one entry per actuated joint. Errors point at the controller key when the
// file sets it, else at the key it disagrees with.
void checkRobotController(const LoadedRobot& robot) {
  const control::WalkingControllerParams& c = robot.config.controller.params;
  const std::vector<std::string>& joints = robot.config.actuated_joints;
  const char* side[] = {"right", "left"};
  for (std::size_t s = 0; s < 2; ++s) {
    const control::LegDefinition& leg = c.biped.legs[s];
    const std::string key = std::string("controller.") + side[s] + "_leg";
    const bool leg_here = robot.origins.contains(key + ".joints");
    const SourceLocation leg_at = leg_here ? robot.where(key + ".joints") : robot.where("actuated_joints");
    // Not set in this file: the leg is the parent robot's (or the default),
    // which a new URDF's joint names need not match.
    const std::string inherited = leg_here ? "" : " (" + key + ".joints is not set in this file: it comes from the robot it extends, or the default; set it here)";
    for (const std::string& joint : leg.joints)
      if (std::find(joints.begin(), joints.end(), joint) == joints.end())
        throw InputError(leg_at, "the controller's " + std::string(side[s]) + " leg drives joint '" + joint +
                                     "', which actuated_joints does not list" + inherited);
    for (const std::string* named : {&leg.abduction_joint, &leg.hip_joint})
      if (std::find(leg.joints.begin(), leg.joints.end(), *named) == leg.joints.end())
        throw InputError(robot.where(key + (named == &leg.abduction_joint ? ".abduction" : ".hip")),
                         "Eq. 31 joint '" + *named + "' is not one of the " + side[s] + " leg's joints");
    if (robot.config.feet[s] != leg.foot.frame)
      throw InputError(robot.origins.contains(key + ".foot") ? robot.where(key + ".foot")
                                                             : robot.where("feet[" + std::to_string(s) + "]"),
                       std::string("the controller has its ") + side[s] + " foot at '" + leg.foot.frame +
                           "', not '" + robot.config.feet[s] + "' (feet are right, left)");
  }
  // Every actuated joint has one role: a leg's, held at its start angle, or
  // moved by the stance IK's posture tasks (a humanoid's waist).
  std::vector<std::string> roles(joints.size());
  const auto claim = [&](const std::string& joint, const std::string& role, const SourceLocation& where) {
    const auto it = std::find(joints.begin(), joints.end(), joint);
    if (it == joints.end())
      throw InputError(where, role + " names joint '" + joint + "', which actuated_joints does not list");
    std::string& taken = roles[static_cast<std::size_t>(it - joints.begin())];
    if (!taken.empty() && taken != role)
      throw InputError(where, "joint '" + joint + "' is in " + taken + " and in " + role + ": one role per joint");
    taken = role;
  };
  for (std::size_t s = 0; s < 2; ++s)
    for (const std::string& joint : c.biped.legs[s].joints)
      claim(joint, std::string("controller.") + side[s] + "_leg", robot.where(std::string("controller.") + side[s] + "_leg"));
  for (const std::string& joint : c.held_joints)
    claim(joint, "controller.held_joints", robot.where("controller.held_joints"));
  for (const std::string& joint : robot.config.controller.torso_joints)
    claim(joint, "controller.torso_joints", robot.where("controller.torso_joints"));
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (roles[i].empty())
      throw InputError(robot.where("actuated_joints"),
                       "actuated joint '" + joints[i] + "' has no role in the controller: list it in a leg, in "
                       "controller.held_joints or in controller.torso_joints");
  for (const std::string& joint : c.passive_joints) {
    const auto it = std::find(joints.begin(), joints.end(), joint);
    if (it == joints.end() || !roles[static_cast<std::size_t>(it - joints.begin())].ends_with("_leg"))
      throw InputError(robot.where("controller.passive_joints"),
                       "controller.passive_joints names '" + joint + "': it must be a leg joint (a passive ankle)");
  }
  for (const control::JointPosition& start : c.start.joints) {
    const auto it = std::find(joints.begin(), joints.end(), start.joint);
    if (it == joints.end() || roles[static_cast<std::size_t>(it - joints.begin())].ends_with("_leg"))
      throw InputError(robot.where("controller.start_posture.joints"),
                       "controller.start_posture.joints names '" + start.joint +
                           "': it must be an actuated joint outside the legs (the leg IK places the legs)");
  }
  const std::pair<const char*, const Eigen::VectorXd*> limits[] = {
      {"position_min", &c.limits.position_min}, {"position_max", &c.limits.position_max},
      {"torque_min", &c.limits.torque_min}, {"torque_max", &c.limits.torque_max}};
  for (const auto& [name, vector] : limits)
    if (static_cast<std::size_t>(vector->size()) != joints.size())
      throw InputError(robot.where(std::string("controller.joint_limits.") + name),
                       "controller.joint_limits." + std::string(name) + " has " + std::to_string(vector->size()) +
                           " entries, one per actuated joint (" + std::to_string(joints.size()) + ") expected");
  for (Eigen::Index i = 0; i < c.limits.position_min.size(); ++i)
    if (!(c.limits.position_min[i] < c.limits.position_max[i]) || !(c.limits.torque_min[i] < c.limits.torque_max[i]))
      throw InputError(robot.where("controller.joint_limits"),
                       "controller.joint_limits: joint '" + joints[static_cast<std::size_t>(i)] +
                           "' needs min < max for position and torque");
}


SimBackendParams simBackendParams(const RobotConfig& robot) {
  SimBackendParams p;
  p.sim = robot.sim.params;
  p.sim.joint_order = robot.actuated_joints;
  p.sim.world.time_step = 1.0 / robot.timing.control_rate;
  p.spring.release_time = robot.timing.release_time;
  p.spring.stiffness = robot.sim.base_spring.stiffness;
  p.spring.damping = robot.sim.base_spring.damping;
  // The servo drives the same actuators the simulator models: one source.
  const sim::ActuatorParams& a = robot.sim.params.actuators;
  p.servo.actuator = {a.gear_ratio, a.torque_constant, a.efficiency, a.current_limit};
  p.servo.gains = robot.sim.servo;
  if (robot.feet.size() == 2) {
    p.feet = {robot.feet[0], robot.feet[1]};
    p.sim.foot_order = robot.feet;
  }
  return p;
}

estimation::EstimatorParams estimatorParams(const RobotConfig& robot) {
  estimation::EstimatorParams ep = robot.estimator.params;
  ep.kinematics.actuated_joints = robot.actuated_joints;
  if (robot.feet.size() == 2) ep.kinematics.foot_frames = {robot.feet[0], robot.feet[1]};
  ep.kinematics.imu_frame = robot.sim.params.imu.frame;
  ep.kinematics.ground_height = robot.controller.params.foot_frame_height;
  ep.mocap.led_name_pattern = robot.sim.params.mocap.led_name_pattern;
  ep.mocap.led_frames = robot.sim.params.mocap.leds;
  return ep;
}

void validateSimExperiment(const LoadedRobot& robot, const Experiment& experiment,
                           const std::map<std::string, SourceLocation>& origins) {
  rejectUnreadSections("sim", unreadSections(robot, experiment), origins);
  const SimBackendParams params = simBackendParams(robot.config);
  checkSimSection(robot, params);
  checkRobotController(robot);
  requireStepsAfterSkip(experiment, origins, "sim.skip_steps", experiment.sim.skip_steps);
  checkTerrain(experiment.sim.terrain, origins);

  constexpr const char* kCannot = "backend sim cannot use this robot: ";
  sim::RobotDescription description;
  try {  // names of the passive ankles and the model mismatch the URDF lacks
    description = sim::parseRobotDescription(robot.urdf_text, robot.urdf_label, params.sim.ankles,
                                             params.sim.model_mismatch);
  } catch (const InputError& e) {
    throw InputError(simKeyLocation(robot, e.reason()).value_or(e.where()), kCannot + e.reason());
  }
  checkFootBoxes(robot, description);
  // What is left (the IMU frame, the LED frames, occlusion LEDs, extra contact
  // boxes, the estimator's frames) the simulator and the estimator check when
  // they are built: build them once, as a run would, and run nothing.
  try {
    const SimBackend backend(std::move(description), params);
    model::ModelOptions options;
    options.jointOrder = robot.config.actuated_joints;
    const model::Model model = model::buildModel(robot.urdf_text, robot.urdf_label, options);
    (void)estimation::makeEstimator(estimatorMode(experiment.sim.estimator), model, estimatorParams(robot.config),
                                    backend.groundTruth());
  } catch (const std::invalid_argument& e) {
    throw InputError(simKeyLocation(robot, e.what()).value_or(SourceLocation{robot.urdf_label, 0, 0}),
                     kCannot + std::string(e.what()));
  }
}

}  // namespace pab::runner
