// Every algorithm runs without touching the heap once Data is built: the
// allocator is replaced in this binary and counted around the calls.
#include <gtest/gtest.h>

#include <random>

#include "model/dynamics.hpp"
#include "support/allocation_counter.hpp"
#include "support/random_state.hpp"
#include "test_models.hpp"

namespace pab::model {
namespace {

class NoAllocation : public ::testing::TestWithParam<Model (*)()> {};

TEST_P(NoAllocation, AlgorithmsDoNotAllocateAfterDataIsBuilt) {
  const Model model = GetParam()();
  Data data(model);
  std::mt19937 rng(5);
  const test::RandomState s = test::randomState(model, rng);
  Eigen::VectorXd qNext(model.nq), dv(model.nv);
  Eigen::MatrixXd J6(6, model.nv), J3(3, model.nv);
  const Eigen::Vector3d offset(0.01, 0.02, 0.03);
  // Mercury's feet, or the tree's last link.
  const int foot = model.findFrame("r_foot").value_or(static_cast<int>(model.frames.size()) - 1);

  // Sanity: the counter sees Eigen's heap (malloc) and operator new.
  long before = test::allocationCount();
  { const Eigen::VectorXd temporary = Eigen::VectorXd::Zero(10); ASSERT_EQ(temporary.size(), 10); }
  ASSERT_GT(test::allocationCount(), before);
  before = test::allocationCount();
  { auto* object = new int(1); delete object; }
  ASSERT_GT(test::allocationCount(), before);

  const long start = test::allocationCount();
  double sink = 0;
  sink += crba(model, data, s.q)(0, 0);
  sink += rnea(model, data, s.q, s.v, s.a)[0];
  sink += nonlinearEffects(model, data, s.q, s.v)[0];
  sink += coriolisCentrifugal(model, data, s.q, s.v)[0];
  sink += gravityForces(model, data, s.q)[0];
  forwardKinematics(model, data, s.q);
  forwardKinematics(model, data, s.q, s.v);
  frameJacobian(model, data, foot, J6);
  pointJacobian(model, data, foot, offset, J3);
  sink += frameJdotV(model, data, foot)[0];
  sink += pointJdotV(model, data, foot, offset)[0];
  sink += frameVelocity(model, data, foot)[0];
  sink += pointVelocity(model, data, foot, offset)[0];
  sink += centerOfMass(model, data, s.q)[0];
  sink += centerOfMass(model, data, s.q, s.v)[0];
  sink += comJacobian(model, data, s.q)(0, 0);
  integrate(model, s.q, s.v, 1e-3, qNext);
  difference(model, s.q, qNext, dv);
  const long used = test::allocationCount() - start;

  EXPECT_EQ(used, 0) << "heap allocations inside the algorithms";
  EXPECT_TRUE(std::isfinite(sink + J6.sum() + J3.sum() + dv.sum()));
}

INSTANTIATE_TEST_SUITE_P(Models, NoAllocation,
                         ::testing::Values(&testing::mercuryModel, &testing::randomTreeModel),
                         [](const auto& info) { return info.index == 0 ? "Mercury" : "RandomTree30"; });

}  // namespace
}  // namespace pab::model
