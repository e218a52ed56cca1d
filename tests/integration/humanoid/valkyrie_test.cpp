// Valkyrie (paper Sec. III-D, Fig. 4) in the ODE simulator with passive,
// damped ankles, on the oracle estimator: the robot file and URDF only, run by
// the controller code Mercury runs. Stage "held": the joint initialisation,
// the lift-up to the 1.05 m walking height and standing, the base held in x-y
// by the virtual spring until release. Walking after the release does not
// work yet (README, "Valkyrie and Atlas"); the tick allocating nothing is
// checked through the first steps it does take.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "backends/closed_loop_setup.hpp"
#include "backends/sim_backend.hpp"
#include "control/walking_controller.hpp"
#include "estimation/estimator.hpp"
#include "experiment_loader.hpp"
#include "sim/robot_description.hpp"
#include "support/allocation_counter.hpp"

namespace pab::runner {
namespace {

struct Loop {
  explicit Loop(const ResolvedExperiment& r)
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
    const long before = test::allocationCount();
    const JointCommand& command = controller.update(sensors);
    const long allocations = test::allocationCount() - before;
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

double tiltOf(const Eigen::VectorXd& q) {
  const Eigen::Matrix3d R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  return std::acos(std::clamp(R(2, 2), -1.0, 1.0));  // angle of the base z axis from vertical
}

TEST(Valkyrie, StandsUpToTheWalkingHeightWithTheBaseHeld) {
  Loop loop(resolveExperiment("valkyrie-oracle"));
  const double release = loop.setup.controller.state_machine.startup.release_time;
  const double lift_end = loop.setup.controller.state_machine.startup.joint_init_duration +
                          loop.setup.controller.state_machine.startup.lift_up_duration;
  const double height = loop.setup.controller.body_height;
  double worst_height = 0.0, worst_tilt = 0.0, worst_held = 0.0;
  while (loop.time() < release - 0.01) {
    loop.tick();
    if (loop.time() < lift_end + 0.2) continue;  // standing: 0.2 s after the lift-up ends
    const sim::GroundTruth& t = loop.backend.simTruth();
    worst_height = std::max(worst_height, std::abs(t.q[2] - height));
    worst_tilt = std::max(worst_tilt, tiltOf(t.q));
    for (const std::string& name : loop.setup.controller.held_joints) {
      const int j = loop.model.jointIndex(name);
      worst_held = std::max(worst_held, std::abs(t.q[7 + j] - loop.controller.startConfiguration()[7 + j]));
    }
    ASSERT_TRUE(loop.sensors.foot_contact[0] && loop.sensors.foot_contact[1]) << "t = " << loop.time();
  }
  EXPECT_LT(worst_height, 0.01);  // the task's standing bound, as for Mercury
  EXPECT_LT(worst_tilt, 0.02);    // rad
  EXPECT_LT(worst_held, 0.05);    // rad: arms, neck and torso yaw hold their start angles
  const control::QpCounts& qp = loop.controller.qpCounts();
  EXPECT_EQ(qp.qp_failed + qp.bad_input + qp.singular_contact, 0);
  EXPECT_GT(qp.solved, 2000);  // the WBDC ran from the lift-up on (1 kHz)
}

// Surface contacts (6-D wrench cone), the 6-D swing IK and the held joints
// allocate nothing either, from the start-up through the swings after the
// release (single and double support, mid-swing plans, touch-downs).
TEST(Valkyrie, ControlTickDoesNotAllocate) {
  Loop loop(resolveExperiment("valkyrie-oracle"));
  const double release = loop.setup.controller.state_machine.startup.release_time;
  long allocations = 0, ticks = 0, plans = 0;
  while (loop.time() < release + 0.6 && loop.controller.phase().steps < 2) {
    allocations += loop.tick();
    if (loop.controller.phase().plan_now) ++plans;
    ++ticks;
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(ticks, 4500);
  EXPECT_GE(plans, 1) << "a mid-swing plan was counted";
}

}  // namespace
}  // namespace pab::runner
