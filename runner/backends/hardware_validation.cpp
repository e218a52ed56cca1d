// validateHardwareExperiment (hardware_config.hpp): what backend `hardware`
// needs of an experiment and its robot, checked before anything connects.
#include <stdexcept>
#include <string>
#include <string_view>

#include "backends/closed_loop_setup.hpp"
#include "backends/expectation_scope.hpp"
#include "estimation/estimator.hpp"
#include "config/value_codec.hpp"
#include "experiment.hpp"
#include "hardware/udp_link.hpp"

namespace pab::runner {

namespace {

// A robot reports no ground truth: these are the claims its estimate can carry.
constexpr std::string_view kHardwareExpectations[] = {"min_steps", "min_survival_rate", "max_survival_rate"};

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
  requireCheckableExpectations(experiment, origins, "hardware", kHardwareExpectations,
                               "it needs the simulator's ground truth");
  // A robot answers each command after its next servo tick: a shorter
  // watchdog would end every run at its first read.
  const double period = 1.0 / robot.config.timing.control_rate;
  if (!(experiment.hardware.timeout > period))
    throw InputError(originOf(origins, "hardware.timeout", top),
                     "hardware.timeout = " + config::formatDouble(experiment.hardware.timeout) +
                         " s must be longer than one control period (1 / timing.control_rate = " +
                         config::formatDouble(period) + " s): the robot answers a command after its next tick");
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

void requireResolvableHost(const Experiment& experiment, const std::map<std::string, SourceLocation>& origins) {
  try {
    hardware::resolveHost(experiment.hardware.host);
  } catch (const hardware::LinkError& e) {
    throw InputError(originOf(origins, "hardware.host", {}), "hardware.host: " + std::string(e.what()));
  }
}

}  // namespace pab::runner
