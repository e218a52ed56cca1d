// planLanding() runs in the control tick (at mid swing): it must not touch the
// heap. Counts every allocation of this binary between the markers.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/lip_planner.hpp"
#include "support/allocation_counter.hpp"

namespace pab::planner {
namespace {

TEST(LipPlannerAllocation, PlanLandingAndPropagateDoNotAllocate) {
  const LipPlannerParams params;  // Table I, facts-file limits
  Eigen::Vector2d com{0.02, -0.01}, vel{0.3, -0.2};
  const Eigen::Vector2d stance{0.0, -0.1};
  double checksum = 0.0;
  test::AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) {
    const LandingPlan plan = planLanding(params, com, vel, stance, 0.165,
                                         i % 2 ? SwingSide::Left : SwingSide::Right);
    const LipState s = propagateLip({com, vel}, plan.position, params.omega(), 0.001);
    checksum += s.position.sum() + (plan.clipped[0] ? 1.0 : 0.0);
    vel *= 1.001;  // vary the input so nothing is hoisted out of the loop
  }
  const long allocations = counter.count();
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(LipPlannerAllocation, CounterSeesAnAllocation) {
  test::AllocationCounter counter;
  auto* volatile p = new double[16];  // the counter would catch a hidden one
  delete[] p;
  EXPECT_GE(counter.count(), 1);
}

}  // namespace
}  // namespace pab::planner
