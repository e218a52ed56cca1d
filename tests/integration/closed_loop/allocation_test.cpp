// The control tick allocates nothing: the backend's read, the controller's
// update (estimator + state machine + planner + kinematics controller + swing
// IK + WBDC + safety), the backend's write and advance (servos + simulator
// step; sim_backend.hpp says so). A replaced global operator new / malloc
// counts every allocation between the markers, over the whole start-up and
// ten steps of walking (every phase, swing start, the mid-swing plan,
// touch-downs), with each estimator (oracle, kinematics, MoCap). Tick 0 is
// left out: ODE sizes its step memory on the first step (reserved once,
// sim/simulator.hpp).
#include <gtest/gtest.h>

#include "closed_loop_harness.hpp"
#include "support/allocation_counter.hpp"

namespace pab::test {
namespace {

long countTickAllocations(estimation::EstimatorMode mode, long* ticks, long* steps, long* plans,
                          control::PlannerState planner_state = control::PlannerState::Base,
                          control::SwingAdjustmentMode adjustment = control::SwingAdjustmentMode::Eq31) {
  control::WalkingControllerParams params = control::mercuryWalkingControllerParams();
  params.planner_state = planner_state;
  params.swing_adjustment.mode = adjustment;
  ClosedLoop loop(params, mercurySimParams(), mode);
  long allocations = 0;
  const double until = params.state_machine.startup.release_time + 10 * 0.4;
  control::FallDetector fall;  // steps are time-scripted: a fallen robot would still count them
  while (loop.backend().simulator().time() < until && loop.controller().phase().steps < 10 &&
         !fall.check(loop.backend().simTruth().q, loop.backend().simulator().time(), loop.controller().phase().steps)) {
    const long before = allocationCount();
    loop.backend().read(loop.sensors());
    const JointCommand& command = loop.controller().update(loop.sensors());
    loop.backend().write(command);
    loop.backend().advance();
    if (*ticks > 0) allocations += allocationCount() - before;
    if (loop.controller().phase().plan_now) ++*plans;
    ++*ticks;
  }
  *steps = loop.controller().phase().steps;
  return allocations;
}

TEST(ClosedLoopAllocation, ControlTickDoesNotAllocate) {
  for (auto mode : {estimation::EstimatorMode::Oracle, estimation::EstimatorMode::Kinematics,
                    estimation::EstimatorMode::Mocap}) {
    long ticks = 0, steps = 0, plans = 0;
    const long allocations = countTickAllocations(mode, &ticks, &steps, &plans);
    EXPECT_EQ(allocations, 0) << estimation::toString(mode);
    EXPECT_GT(ticks, 6000) << "the loop must cover the start-up and walking";
    EXPECT_EQ(steps, 10) << estimation::toString(mode) << ": ten steps walked";
    EXPECT_GE(plans, 9) << "a mid-swing plan per step (the release step's too)";
  }
}

// The ablation's planner state (whole-body CoM and angular momentum) too.
TEST(ClosedLoopAllocation, ControlTickWithTheAlipPlannerStateDoesNotAllocate) {
  long ticks = 0, steps = 0, plans = 0;
  EXPECT_EQ(countTickAllocations(estimation::EstimatorMode::Mocap, &ticks, &steps, &plans, control::PlannerState::Alip), 0);
  EXPECT_EQ(steps, 10);
  EXPECT_GE(plans, 9);
}

// The ablation's swing leg, re-solved under the body's tilt every swing tick.
TEST(ClosedLoopAllocation, ControlTickWithTheLegIkSwingAdjustmentDoesNotAllocate) {
  long ticks = 0, steps = 0, plans = 0;
  EXPECT_EQ(countTickAllocations(estimation::EstimatorMode::Mocap, &ticks, &steps, &plans, control::PlannerState::Base,
                                 control::SwingAdjustmentMode::LegIk),
            0);
  EXPECT_EQ(steps, 10);
  EXPECT_GE(plans, 9);
}

// The counter itself sees allocations (so a zero above means something).
TEST(ClosedLoopAllocation, CounterSeesAnEigenAllocation) {
  const long before = allocationCount();
  Eigen::VectorXd v(100);
  v.setZero();
  EXPECT_GE(allocationCount() - before, 1);
  EXPECT_EQ(v.sum(), 0.0);
}

}  // namespace
}  // namespace pab::test
