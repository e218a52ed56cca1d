// Stage 2: the base held in x-y by the virtual spring (the experimenter's
// hands): joint initialisation, lift-up to 0.89 m, then 10 s of standing in
// double support. The base height must stay within 1 cm of 0.89 m.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "closed_loop_harness.hpp"

namespace pab::test {
namespace {

TEST(ClosedLoopStanding, LiftsUpAndStandsTenSecondsAtBodyHeight) {
  control::WalkingControllerParams params = control::mercuryWalkingControllerParams();
  const double stand_start = params.state_machine.startup.joint_init_duration + params.state_machine.startup.lift_up_duration;
  params.state_machine.startup.release_time = stand_start + 10.0;  // never released here
  runner::SimBackendParams sim = mercurySimParams();
  sim.spring.release_time = params.state_machine.startup.release_time;

  ClosedLoop loop(params, sim, estimation::EstimatorMode::Oracle);
  if (const char* dir = std::getenv("PAB_CLOSED_LOOP_LOG")) loop.openLog(std::string(dir) + "/standing.csv", 15);

  // Start-up until the end of the lift-up.
  LoopResult r = loop.run(stand_start, 0);
  ASSERT_FALSE(r.fall.fallen) << "fell at t = " << r.fall.time;
  double worst = 0.0;
  while (loop.backend().simulator().time() < stand_start + 10.0 - 1e-9) {
    loop.tick();
    worst = std::max(worst, std::abs(loop.backend().simTruth().q[2] - params.body_height));
  }
  EXPECT_LT(worst, 0.01) << "largest base height error while standing [m]";
  EXPECT_EQ(loop.controller().qpCounts().qp_failed, 0);
  EXPECT_EQ(loop.controller().safety().mode, control::SafetyMode::Normal);
}

}  // namespace
}  // namespace pab::test
