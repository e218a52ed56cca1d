// Atlas (paper Sec. III-D, Fig. 4) in the ODE simulator with passive, damped
// ankles, on the oracle estimator: robots/atlas (URDF and robot file) only,
// run by the controller code Mercury and Valkyrie run. Stage "held", as
// Valkyrie's: the joint initialisation, the lift-up to the 0.872 m walking
// height (facts) and standing, the base held in x-y by the virtual spring
// until the release. Walking after the release does not work yet
// (docs/humanoids.md). One run to the release, shared by the assertions
// (CI time); the tick's allocations are counted in it (double support only:
// the swings' code is Valkyrie's, tested through its first steps).
#include <gtest/gtest.h>

#include "humanoid_loop.hpp"

namespace pab::runner {
namespace {

TEST(Atlas, StandsUpToTheWalkingHeightWithTheBaseHeld) {
  humanoid::HumanoidLoop loop(resolveExperiment("atlas-oracle"));
  ASSERT_EQ(loop.model.nv, 33);  // facts: 27 actuated joints
  const humanoid::StandingRecord r = humanoid::standUntilRelease(loop);
  EXPECT_LT(r.worst_height, 0.01);  // m, the standing bound Mercury and Valkyrie meet
  EXPECT_LT(r.worst_tilt, 0.02);    // rad
  EXPECT_LT(r.worst_held, 0.05);    // rad: arms and torso yaw hold their start angles
  EXPECT_LT(r.lost_contact_at, 0.0) << "a foot left the ground while standing";
  const control::QpCounts& qp = loop.controller.qpCounts();
  EXPECT_EQ(qp.qp_failed + qp.bad_input + qp.singular_contact, 0);
  EXPECT_GT(qp.solved, 2000);  // the WBDC ran from the lift-up on (1 kHz)
  EXPECT_EQ(r.allocations, 0) << "over " << r.ticks << " control ticks";
  RecordProperty("worst_height_m", std::to_string(r.worst_height));
  RecordProperty("worst_tilt_rad", std::to_string(r.worst_tilt));
  RecordProperty("worst_held_rad", std::to_string(r.worst_held));
}

}  // namespace
}  // namespace pab::runner
