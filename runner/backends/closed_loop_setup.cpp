#include "backends/closed_loop_setup.hpp"

#include "control/walking_controller.hpp"
#include "estimation/estimator.hpp"
#include "experiment.hpp"
#include "model/urdf_loader.hpp"

namespace pab::runner {

ClosedLoopSetup makeClosedLoopSetup(const Experiment& experiment, bool swing_adjustment) {
  ClosedLoopSetup s;
  s.robot = loadRobot(experiment.robot, SourceLocation{});
  s.controller = s.robot.config.controller.params;  // the robot file's controller section
  s.controller.planner = experiment.planner;
  s.controller.swing_adjustment.enabled = swing_adjustment;
  const RobotTiming& timing = s.robot.config.timing;
  control::StartupParams& startup = s.controller.state_machine.startup;
  startup.joint_init_duration = timing.init_duration;
  startup.lift_up_duration = timing.lift_duration;
  startup.release_time = timing.release_time;
  control::WalkParams& walk = s.controller.state_machine.walk;
  walk.double_support_duration = timing.double_support;
  walk.liftoff_transition_duration = timing.transition;
  walk.touchdown_transition_duration = timing.touchdown_transition;
  walk.swing_duration = timing.swing;
  s.sim = simBackendParams(s.robot.config);  // the same parameters validateSimExperiment checks
  return s;
}

model::Model buildControllerModel(const LoadedRobot& robot, const sim::ActuatorParams& act) {
  model::ModelOptions options;
  options.jointOrder = robot.config.actuated_joints;
  for (const std::string& j : options.jointOrder)
    options.rotorInertia[j] = act.rotor_inertia * act.gear_ratio * act.gear_ratio;  // reflected (Eq. 9: A + rotor)
  return model::buildModel(robot.urdf_text, robot.urdf_path, options);
}

Eigen::VectorXd startConfiguration(const ClosedLoopSetup& setup, const model::Model& model) {
  // The controller computes its start posture (leg IK) when built; any
  // estimator will do for that, and the kinematic one needs no simulator.
  auto estimator = estimation::makeEstimator(estimation::EstimatorMode::Kinematics, model,
                                             estimatorParams(setup.robot.config), nullptr);
  const control::WalkingController controller(model, setup.controller, *estimator);
  return controller.startConfiguration();
}

}  // namespace pab::runner
