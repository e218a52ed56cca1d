// The seeded push at the release (experiment key sim.release_push, the
// "initial perturbation seeds"): each seed draws a direction and a magnitude
// within the bound, the same seed the same push; and the simulator really
// delivers it: in zero gravity a floating Mercury's whole-body momentum
// changes by exactly the impulse (Newton's second law on the whole body,
// checked through the controller model's CoM velocity, a second algorithm).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "closed_loop_harness.hpp"
#include "model/center_of_mass.hpp"

namespace pab::test {
namespace {

TEST(ReleasePush, IsSeededBoundedAndPointsEveryWay) {
  const double impulse = 2.0, duration = 0.1, release = 4.5;  // N s, s, s
  std::array<int, 4> quadrants{};
  double largest = 0.0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const runner::BasePush p = runner::releasePush(impulse, duration, release, seed);
    EXPECT_EQ(p.start, release);
    EXPECT_EQ(p.duration, duration);
    const double applied = p.force.norm() * p.duration;
    EXPECT_LE(applied, impulse + 1e-12);
    largest = std::max(largest, applied);
    ++quadrants[(p.force.x() > 0 ? 1 : 0) + (p.force.y() > 0 ? 2 : 0)];
    const runner::BasePush again = runner::releasePush(impulse, duration, release, seed);
    EXPECT_EQ(again.force, p.force);
  }
  EXPECT_GT(largest, 0.95 * impulse);  // uniform magnitudes reach the bound
  for (int n : quadrants) EXPECT_GT(n, 60);  // of 100 expected each
  EXPECT_NE(runner::releasePush(impulse, duration, release, 1).force,
            runner::releasePush(impulse, duration, release, 2).force);
  const runner::BasePush none = runner::releasePush(0.0, duration, release, 1);
  EXPECT_EQ(none.duration, 0.0);
  EXPECT_EQ(none.force, Eigen::Vector2d::Zero());
}

TEST(ReleasePush, ChangesTheFloatingRobotsMomentumByTheImpulse) {
  runner::SimBackendParams sim = mercurySimParams();
  sim.sim.world.gravity = 0.0;
  sim.sim.model_mismatch.links.clear();  // the controller model is then the simulated robot
  sim.spring.enabled = false;
  sim.push.force = {12.0, -7.0};  // N
  sim.push.start = 0.02;          // s
  sim.push.duration = 0.05;       // s
  runner::SimBackend backend(mercuryUrdf(), sim);
  const model::Model model = mercuryControllerModel(sim.sim.actuators);
  model::Data data(model);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nq);
  q0[3] = 1.0;
  q0[2] = 1.5;  // m, far above the floor
  q0.tail(6) << 0.0, -0.45, 0.9, 0.0, -0.45, 0.9;
  backend.place(model, q0);
  JointCommand hold;
  hold.resize(6);
  hold.q_desired = q0.tail(6);  // the servos hold the posture; internal forces only
  const auto comVelocity = [&] {
    model::centerOfMass(model, data, backend.simTruth().q, backend.simTruth().v);
    return Eigen::Vector3d(data.comVelocity);
  };
  const Eigen::Vector3d before = comVelocity();
  EXPECT_LT(before.norm(), 1e-9);
  const double dt = backend.timeStep();
  while (backend.simulator().time() < 0.2 - 0.5 * dt) {
    backend.write(hold);
    backend.advance();
  }
  const Eigen::Vector3d expected = Eigen::Vector3d(12.0, -7.0, 0.0) * 0.05 / model.mass;  // m/s
  const Eigen::Vector3d after = comVelocity();
  EXPECT_LT((after - expected).norm(), 1e-3 * expected.norm()) << after.transpose() << " vs " << expected.transpose();
}

}  // namespace
}  // namespace pab::test
