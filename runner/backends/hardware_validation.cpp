// validateHardwareExperiment (hardware_config.hpp): what backend `hardware`
// needs of an experiment and its robot, checked before anything connects.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "backends/closed_loop_setup.hpp"
#include "estimation/estimator.hpp"
#include "experiment.hpp"

namespace pab::runner {

namespace {

// The expect: keys an experiment sets.
struct SetExpectations {
  std::vector<std::string> keys;
  template <class T>
  void field(const char* name, std::optional<T>& value, const config::FieldMeta&) {
    if (value) keys.emplace_back(name);
  }
};

// A robot reports no ground truth: these are the claims its estimate can carry.
constexpr const char* kHardwareExpectations[] = {"min_steps", "min_survival_rate", "max_survival_rate"};

}  // namespace

void validateHardwareExperiment(const LoadedRobot& robot, const Experiment& experiment,
                                const std::map<std::string, SourceLocation>& origins) {
  const SourceLocation top = originOf(origins, "backend", {});
  checkRobotController(robot);
  if (experiment.hardware.estimator == SimEstimator::oracle)
    throw InputError(originOf(origins, "hardware.estimator", top),
                     "backend hardware has no ground truth: hardware.estimator must be kinematics or mocap, not oracle");
  if (experiment.seeds != 1)
    throw InputError(originOf(origins, "seeds", top), "backend hardware runs one robot once: seeds must be 1, got " +
                                                    std::to_string(experiment.seeds));
  SetExpectations set;
  Expectations expect = experiment.expect;
  expect.describe(set);
  for (const std::string& key : set.keys) {
    bool allowed = false;
    for (const char* ok : kHardwareExpectations) allowed = allowed || key == ok;
    if (!allowed)
      throw InputError(originOf(origins, "expect." + key, originOf(origins, "expect", top)),
                       "backend hardware cannot check expect." + key +
                           ": it needs the simulator's ground truth (backend hardware checks expect.min_steps, "
                           "expect.min_survival_rate and expect.max_survival_rate)");
  }
  // The estimator's frames (IMU, feet, LEDs) exist: build it once, as a run would.
  try {
    const ClosedLoopSetup setup = makeClosedLoopSetup(experiment, experiment.hardware.swing_adjustment);
    const model::Model model = buildControllerModel(setup.robot, setup.sim.sim.actuators);
    (void)estimation::makeEstimator(estimatorMode(experiment.hardware.estimator), model,
                                    estimatorParams(robot.config));
  } catch (const std::invalid_argument& e) {
    throw InputError(robot.where("estimator"), "backend hardware cannot use this robot: " + std::string(e.what()));
  }
}

}  // namespace pab::runner
