// Valkyrie (paper Sec. III-D, Fig. 4) in the ODE simulator with passive,
// damped ankles, on the oracle estimator: the robot file and URDF only, run by
// the controller code Mercury runs. Stage "held": the joint initialisation,
// the lift-up to the 1.05 m walking height and standing, the base held in x-y
// by the virtual spring until release. Walking after the release does not
// work yet (docs/humanoids.md); the tick allocating nothing is
// checked through the first steps it does take. The ablation with
// torque-controlled ankles (as the authors' release ran it) walks: that test,
// over pushed seeds, is PabCommand.ValkyrieWithActuatedAnklesWalksTwentyStepsInPushedSeeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "control/fall_detector.hpp"
#include "humanoid_loop.hpp"

namespace pab::runner {
namespace {

using humanoid::HumanoidLoop;

// One valkyrie-oracle run for both checks (ctest runs each test case in its
// own process, and a start-up costs about 5 s): standing until the release,
// then on into the first swings.
TEST(Valkyrie, StandsUpWithTheBaseHeldAndItsTickDoesNotAllocate) {
  HumanoidLoop loop(resolveExperiment("valkyrie-oracle"));
  const humanoid::StandingRecord r = humanoid::standUntilRelease(loop);
  EXPECT_LT(r.worst_height, 0.01);  // the task's standing bound, as for Mercury
  EXPECT_LT(r.worst_tilt, 0.02);    // rad
  EXPECT_LT(r.worst_held, 0.05);    // rad: arms, neck and torso yaw hold their start angles
  EXPECT_LT(r.lost_contact_at, 0.0) << "a foot left the ground while standing";
  const control::QpCounts& qp = loop.controller.qpCounts();
  EXPECT_EQ(qp.qp_failed + qp.bad_input + qp.singular_contact, 0);
  EXPECT_GT(qp.solved, 2000);  // the WBDC ran from the lift-up on (1 kHz)

  // Surface contacts (6-D wrench cone), the 6-D swing IK and the held joints
  // allocate nothing either, from the start-up through the swings after the
  // release (single and double support, mid-swing plans, touch-downs).
  long allocations = r.allocations, ticks = r.ticks, plans = 0;
  const double release = loop.setup.controller.state_machine.startup.release_time;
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
