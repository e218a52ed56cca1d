#pragma once
// What a closed loop is built from, for every tick-level backend alike: the
// robot file, the walking controller's parameters (the robot's controller
// section with the experiment's planner, the Eq. 31 switch and the robot's
// timings), the simulator's parameters (backend sim, and `pab bridge`, which
// simulates the robot backend hardware talks to), and the controller's model.
// One function, so the three cannot drift apart: a run through the bridge
// equals the same run on backend sim.

#include <string>

#include "backends/sim_backend.hpp"
#include "control/walking_controller_params.hpp"
#include "model/model.hpp"
#include "robot_config.hpp"

namespace pab::runner {

struct Experiment;

// s, the time a run of `steps` steps may take after the release: twice the
// nominal step period of the walking timing (Mercury: 0.41 s) per step. The
// state machine is time-scripted, so only a stalled run reaches it.
inline double runTimeBound(const control::WalkParams& walk, int steps) {
  const double period = walk.double_support_duration + walk.liftoff_transition_duration + walk.swing_duration +
                        walk.touchdown_transition_duration;
  return 2.0 * period * steps;
}

struct ClosedLoopSetup {
  LoadedRobot robot;
  control::WalkingControllerParams controller;
  SimBackendParams sim;  // without terrain: the caller adds experiment.sim.terrain where it applies
};

ClosedLoopSetup makeClosedLoopSetup(const Experiment& experiment, bool swing_adjustment);

// The controller's model of the robot: the URDF with the robot's actuated
// joint order and each motor's rotor inertia reflected through its gear
// (paper Eq. 9: A plus the rotor terms on the actuated diagonal).
model::Model buildControllerModel(const LoadedRobot& robot, const sim::ActuatorParams& actuators);

// Where the robot starts (project convention q, joints in actuated order): the
// posture the controller's joint initialisation drives to, on its feet.
Eigen::VectorXd startConfiguration(const ClosedLoopSetup& setup, const model::Model& model);

}  // namespace pab::runner
