// validateSimExperiment (sim_backend_config.hpp): what backend `sim` needs of
// an experiment and its robot, checked before a run directory exists.
#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "backends/sim_backend.hpp"
#include "config/did_you_mean.hpp"
#include "control/biped.hpp"
#include "estimation/estimator.hpp"
#include "experiment.hpp"
#include "model/urdf_loader.hpp"
#include "robot_config.hpp"

namespace pab::runner {

namespace {

SourceLocation at(const std::map<std::string, SourceLocation>& origins, const std::string& key,
                  const SourceLocation& otherwise) {
  const auto it = origins.find(key);
  return it != origins.end() ? it->second : otherwise;
}

// The simulator steps at the control rate: its parameters bound that rate
// (contact stability, the SEA servo rate, the MoCap packet period).
void checkControlRate(const LoadedRobot& robot, const SimBackendParams& params) {
  const std::vector<std::string> problems = params.sim.validate();
  if (problems.empty()) return;
  std::ostringstream why;
  why << "backend sim steps the simulator at timing.control_rate = " << robot.config.timing.control_rate
      << " Hz (time step " << params.sim.world.time_step << " s), which its parameters do not allow: " << problems.front();
  throw InputError(robot.where("timing.control_rate"), why.str());
}

// Mercury's controller (control::mercuryBiped) drives its own joints and feet
// by name; the robot file has to name the same ones.
void checkControllerNames(const LoadedRobot& robot) {
  const control::BipedDefinition biped = control::mercuryBiped();
  const std::vector<std::string>& joints = robot.config.actuated_joints;
  std::size_t driven = 0;
  for (const control::LegDefinition& leg : biped.legs) {
    driven += leg.joints.size();
    for (const std::string& joint : leg.joints)
      if (std::find(joints.begin(), joints.end(), joint) == joints.end())
        throw InputError(robot.where("actuated_joints"),
                         "backend sim: Mercury's controller (control::mercuryBiped) drives joint '" + joint +
                             "', which actuated_joints does not list");
  }
  if (joints.size() != driven)
    throw InputError(robot.where("actuated_joints"),
                     "backend sim: Mercury's controller drives " + std::to_string(driven) + " joints, actuated_joints lists " +
                         std::to_string(joints.size()));
  const char* side[] = {"right", "left"};
  for (std::size_t s = 0; s < 2; ++s) {
    const std::string& expected = biped.legs[s].foot.frame;
    if (robot.config.feet[s] != expected)
      throw InputError(robot.where("feet[" + std::to_string(s) + "]"),
                       std::string("backend sim: Mercury's controller has its ") + side[s] + " foot at '" + expected +
                           "', not '" + robot.config.feet[s] + "' (feet are right, left)");
  }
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

// Statistics start after sim.skip_steps; an expectation on them needs steps left.
void checkSkipSteps(const Experiment& e, const std::map<std::string, SourceLocation>& origins) {
  if (e.sim.skip_steps < e.steps) return;
  const char* checked = e.expect.max_lateral_velocity       ? "expect.max_lateral_velocity"
                        : e.expect.max_lateral_position     ? "expect.max_lateral_position"
                        : e.expect.max_step                 ? "expect.max_step"
                        : e.expect.min_median_landing_error ? "expect.min_median_landing_error"
                        : e.expect.max_median_landing_error ? "expect.max_median_landing_error"
                        : e.expect.min_median_landing_error_within_reach ? "expect.min_median_landing_error_within_reach"
                        : e.expect.max_median_landing_error_within_reach ? "expect.max_median_landing_error_within_reach"
                                                            : nullptr;
  if (!checked) return;
  throw InputError(at(origins, "sim.skip_steps", at(origins, "steps", at(origins, checked, {}))),
                   "sim.skip_steps = " + std::to_string(e.sim.skip_steps) + " leaves none of the " +
                       std::to_string(e.steps) + " steps for the statistics " + checked +
                       " checks: sim.skip_steps must be < steps");
}

}  // namespace

SimBackendParams simBackendParams(const RobotConfig& robot) {
  SimBackendParams p;
  p.sim.joint_order = robot.actuated_joints;
  p.sim.world.time_step = 1.0 / robot.timing.control_rate;
  p.spring.release_time = robot.timing.release_time;
  if (robot.feet.size() == 2) p.feet = {robot.feet[0], robot.feet[1]};
  return p;
}

void validateSimExperiment(const LoadedRobot& robot, const Experiment& experiment,
                           const std::map<std::string, SourceLocation>& origins) {
  if (robot.config.name != "mercury")
    throw InputError(robot.where("name"), "backend sim has controller parameters for robot 'mercury' only, not for '" +
                                              robot.config.name + "'");
  const SimBackendParams params = simBackendParams(robot.config);
  checkControlRate(robot, params);
  checkControllerNames(robot);
  checkSkipSteps(experiment, origins);

  constexpr const char* kCannot = "backend sim cannot use this robot: ";
  sim::RobotDescription description;
  try {  // names of the passive ankles and the model mismatch the URDF lacks
    description = sim::parseRobotDescription(robot.urdf_text, robot.urdf_label, params.sim.ankles,
                                             params.sim.model_mismatch);
  } catch (const InputError& e) {
    throw InputError(e.where(), kCannot + e.reason());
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
    estimation::EstimatorParams ep;
    ep.kinematics.actuated_joints = robot.config.actuated_joints;
    ep.kinematics.foot_frames = {params.feet[0], params.feet[1]};
    (void)estimation::makeEstimator(estimatorMode(experiment.sim.estimator), model, ep, backend.groundTruth());
  } catch (const std::invalid_argument& e) {
    throw InputError(SourceLocation{robot.urdf_label, 0, 0}, kCannot + std::string(e.what()));
  }
}

}  // namespace pab::runner
