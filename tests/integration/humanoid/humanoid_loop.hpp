#pragma once
// The closed loop of a humanoid experiment (oracle estimator, ODE simulator)
// tick by tick, and the stand-up record the humanoid tests assert on. Shared
// by valkyrie_test.cpp and atlas_test.cpp. It includes the allocation
// counter, which replaces the global allocator: include it from the one .cpp
// of a test binary.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "backends/closed_loop_setup.hpp"
#include "backends/sim_backend.hpp"
#include "control/walking_controller.hpp"
#include "estimation/estimator.hpp"
#include "experiment_loader.hpp"
#include "sim/robot_description.hpp"
#include "support/allocation_counter.hpp"

namespace pab::runner::humanoid {

struct HumanoidLoop {
  explicit HumanoidLoop(const ResolvedExperiment& r)
      : setup(makeClosedLoopSetup(r.config, r.config.sim.swing_adjustment)),
        model(buildControllerModel(setup.robot, setup.sim.sim.actuators)),
        backend(sim::parseRobotDescription(setup.robot.urdf_text, setup.robot.urdf_path, setup.sim.sim.ankles,
                                           setup.sim.sim.model_mismatch),
                setup.sim),
        estimator(estimation::makeEstimator(estimation::EstimatorMode::Oracle, model,
                                            estimatorParams(setup.robot.config), backend.groundTruth())),
        controller(model, setup.controller, *estimator) {
    backend.place(model, controller.startConfiguration());
    sensors = backend.makeSensorData();
  }
  // One tick; returns the heap allocations of the control tick alone.
  long tick() {
    backend.read(sensors);
    const long before = pab::test::allocationCount();
    const JointCommand& command = controller.update(sensors);
    const long allocations = pab::test::allocationCount() - before;
    backend.write(command);
    backend.advance();
    return allocations;
  }
  double time() { return backend.simulator().time(); }
  ClosedLoopSetup setup;
  model::Model model;
  SimBackend backend;
  std::unique_ptr<estimation::Estimator> estimator;
  control::WalkingController controller;
  SensorData sensors;
};

// Angle of the base z axis from vertical, rad (q: project convention).
inline double tiltOf(const Eigen::VectorXd& q) {
  const Eigen::Matrix3d R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  return std::acos(std::clamp(R(2, 2), -1.0, 1.0));
}

// The worst errors while standing with the base held: from 0.2 s after the
// lift-up ends until just before the release (ground truth).
struct StandingRecord {
  double worst_height = 0.0;      // m, |base z - controller.body_height|
  double worst_tilt = 0.0;        // rad
  double worst_held = 0.0;        // rad, a held joint from its start angle
  double lost_contact_at = -1.0;  // s, first time a foot switch opened while standing (-1: never)
  long allocations = 0;           // heap allocations of every control tick from the start
  long ticks = 0;
};

// Runs the loop from its start to just before the release.
inline StandingRecord standUntilRelease(HumanoidLoop& loop) {
  const double release = loop.setup.controller.state_machine.startup.release_time;
  const double lift_end = loop.setup.controller.state_machine.startup.joint_init_duration +
                          loop.setup.controller.state_machine.startup.lift_up_duration;
  const double height = loop.setup.controller.body_height;
  const Eigen::VectorXd& start = loop.controller.startConfiguration();
  StandingRecord r;
  while (loop.time() < release - 0.01) {
    r.allocations += loop.tick();
    ++r.ticks;
    if (loop.time() < lift_end + 0.2) continue;  // standing: 0.2 s after the lift-up ends
    const Eigen::VectorXd& q = loop.backend.simTruth().q;
    r.worst_height = std::max(r.worst_height, std::abs(q[2] - height));
    r.worst_tilt = std::max(r.worst_tilt, tiltOf(q));
    for (const std::string& name : loop.setup.controller.held_joints) {
      const int j = 7 + loop.model.jointIndex(name);
      r.worst_held = std::max(r.worst_held, std::abs(q[j] - start[j]));
    }
    if (r.lost_contact_at < 0.0 && !(loop.sensors.foot_contact[0] && loop.sensors.foot_contact[1]))
      r.lost_contact_at = loop.time();
  }
  return r;
}

}  // namespace pab::runner::humanoid
