// LIP planner (paper Eq. 11-16) against RK4 integration of Eq. 11.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/lip_planner.hpp"

namespace pab::planner {
namespace {

// One axis of Eq. 11, xddot = w^2 (x - p), integrated with classical RK4: an
// independent check of the closed-form propagateLip().
struct Rk4Axis {
  double x, v;
};

Rk4Axis integrateRk4(Rk4Axis s, double foot, double omega, double duration, double dt) {
  const double w2 = omega * omega;
  auto f = [&](const Rk4Axis& z) { return Rk4Axis{z.v, w2 * (z.x - foot)}; };
  const int n = static_cast<int>(std::ceil(duration / dt));
  const double h = duration / n;
  for (int i = 0; i < n; ++i) {
    const Rk4Axis k1 = f(s);
    const Rk4Axis k2 = f({s.x + 0.5 * h * k1.x, s.v + 0.5 * h * k1.v});
    const Rk4Axis k3 = f({s.x + 0.5 * h * k2.x, s.v + 0.5 * h * k2.v});
    const Rk4Axis k4 = f({s.x + h * k3.x, s.v + h * k3.v});
    s.x += h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    s.v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  }
  return s;
}

LipPlannerParams unlimited(double kappa_x, double kappa_y) {
  LipPlannerParams p;
  p.kappa = {kappa_x, kappa_y};
  p.limits.x_min = -10.0;
  p.limits.x_max = 10.0;
  p.limits.y_min = -10.0;  // no lateral side constraint in this test
  p.limits.y_max = 10.0;
  p.limits.max_com_velocity = 100.0;
  return p;
}

TEST(LipPlanner, ClosedFormPropagationMatchesRk4) {
  const double omega = LipPlannerParams{}.omega();
  const LipState s0{{0.05, -0.03}, {0.4, -0.25}};
  const Eigen::Vector2d foot{-0.02, 0.1};
  const LipState s1 = propagateLip(s0, foot, omega, 0.27);
  for (int axis = 0; axis < 2; ++axis) {
    const Rk4Axis r = integrateRk4({s0.position[axis], s0.velocity[axis]}, foot[axis], omega,
                                   0.27, 1e-4);
    EXPECT_NEAR(s1.position[axis], r.x, 1e-10);
    EXPECT_NEAR(s1.velocity[axis], r.v, 1e-10);
  }
}

TEST(LipPlanner, PlannedFootStopsTheComAtTPrime) {
  const LipPlannerParams params = unlimited(0.0, 0.0);
  const double omega = params.omega();
  const Eigen::Vector2d com{0.03, -0.04}, vel{0.35, 0.22}, stance{-0.05, -0.12};
  const double time_to_switch = 0.165;  // half of the 0.33 s swing (facts file)
  const LandingPlan plan =
      planLanding(params, com, vel, stance, time_to_switch, SwingSide::Left);

  for (int axis = 0; axis < 2; ++axis) {
    // The predicted switching state, integrated independently.
    const Rk4Axis at_switch =
        integrateRk4({com[axis], vel[axis]}, stance[axis], omega, time_to_switch, 1e-5);
    EXPECT_NEAR(plan.predicted_switch_pos[axis], at_switch.x, 1e-9);
    EXPECT_NEAR(plan.predicted_switch_vel[axis], at_switch.v, 1e-9);
    EXPECT_FALSE(plan.clipped[axis]);
    // From the switching state about the planned foot, the velocity is zero at t'.
    const Rk4Axis at_t_prime = integrateRk4({at_switch.x, at_switch.v}, plan.position[axis],
                                            omega, params.t_prime[axis], 1e-5);
    EXPECT_NEAR(at_t_prime.v, 0.0, 1e-6) << "axis " << axis;
  }
}

TEST(LipPlanner, KappaShiftsTheFootAwayFromTheTargetAndTheComReturns) {
  LipPlannerParams plain = unlimited(0.0, 0.0);
  LipPlannerParams biased = unlimited(0.12, 0.09);  // paper Table I
  biased.target = {0.1, -0.05};
  plain.target = biased.target;
  const double omega = plain.omega();
  const Eigen::Vector2d com{0.3, -0.2}, vel{0.1, 0.05}, stance{0.25, -0.3};
  const LandingPlan p0 = planLanding(plain, com, vel, stance, 0.1, SwingSide::Left);
  const LandingPlan pk = planLanding(biased, com, vel, stance, 0.1, SwingSide::Left);
  for (int axis = 0; axis < 2; ++axis) {
    const double offset = pk.predicted_switch_pos[axis] - biased.target[axis];
    // Eq. 16: the foot moves by kappa (x - target), i.e. away from the target.
    EXPECT_NEAR(pk.position[axis] - p0.position[axis], biased.kappa[axis] * offset, 1e-12);
    // So the velocity reverses before t' and, at t', points back to the target.
    const Rk4Axis at_t_prime =
        integrateRk4({pk.predicted_switch_pos[axis], pk.predicted_switch_vel[axis]},
                     pk.position[axis], omega, biased.t_prime[axis], 1e-5);
    EXPECT_LT(at_t_prime.v * offset, 0.0) << "axis " << axis;
  }
}

TEST(LipPlanner, ClipsToTheStepLimitsOnTheSwingSide) {
  LipPlannerParams params;  // facts-file limits: x in [-0.35, 0.35], |y| in [0.08, 0.45]
  params.kappa = {0.0, 0.0};
  const Eigen::Vector2d stance{1.0, 0.5};
  const double omega = params.omega();
  const double c = 1.0 / (std::tanh(omega * 0.18) * omega);  // coth(w t') / w

  // CoM over the stance foot moving forward and left at 1.0 m/s: the unclipped
  // step would be 1.0 * c = 0.56 m on both axes.
  const Eigen::Vector2d vel{1.0, 1.0};
  ASSERT_GT(c, 0.45);
  const LandingPlan left = planLanding(params, stance, vel, stance, 0.0, SwingSide::Left);
  EXPECT_TRUE(left.clipped[0]);
  EXPECT_TRUE(left.clipped[1]);
  EXPECT_NEAR(left.position.x() - stance.x(), 0.35, 1e-15);
  EXPECT_NEAR(left.position.y() - stance.y(), 0.45, 1e-15);

  // A right swing foot may not land left of the stance foot: the legs would cross.
  const LandingPlan right = planLanding(params, stance, vel, stance, 0.0, SwingSide::Right);
  EXPECT_TRUE(right.clipped[1]);
  EXPECT_NEAR(right.position.y() - stance.y(), -0.08, 1e-15);

  // Backward and slightly right: x clipped at -0.35, y inside [-0.45, -0.08] for a right swing.
  const Eigen::Vector2d back{-1.0, -0.3};
  const LandingPlan r2 = planLanding(params, stance, back, stance, 0.0, SwingSide::Right);
  EXPECT_TRUE(r2.clipped[0]);
  EXPECT_FALSE(r2.clipped[1]);
  EXPECT_NEAR(r2.position.x() - stance.x(), -0.35, 1e-15);
  EXPECT_NEAR(r2.position.y() - stance.y(), -0.3 * c, 1e-12);
  // The same lateral motion is infeasible for a left swing: clipped to +0.08.
  const LandingPlan l2 = planLanding(params, stance, back, stance, 0.0, SwingSide::Left);
  EXPECT_TRUE(l2.clipped[1]);
  EXPECT_NEAR(l2.position.y() - stance.y(), 0.08, 1e-15);

  // Beyond reach: past the outer limits only. The 0.56 m steps are; the
  // inner lateral limit (legs would cross) is not, and neither is a step
  // inside the limits.
  EXPECT_TRUE(left.beyond_reach[0]);
  EXPECT_TRUE(left.beyond_reach[1]);
  EXPECT_FALSE(right.beyond_reach[1]);
  EXPECT_TRUE(r2.beyond_reach[0]);  // x below x_min
  EXPECT_FALSE(r2.beyond_reach[1]);
  EXPECT_FALSE(l2.beyond_reach[1]);
}

TEST(LipPlanner, VelocityLimitCapsTheVelocityTheFootIsPlannedFor) {
  LipPlannerParams params = unlimited(0.0, 0.0);
  params.limits.max_com_velocity = 1.3;  // facts file
  const Eigen::Vector2d stance{0.0, 0.0};
  const LandingPlan plan =
      planLanding(params, stance, {3.0, -0.5}, stance, 0.0, SwingSide::Left);
  EXPECT_TRUE(plan.velocity_clipped[0]);
  EXPECT_FALSE(plan.velocity_clipped[1]);
  const double omega = params.omega();
  EXPECT_NEAR(plan.position.x(), velocityReversalLanding(0.0, 1.3, omega, 0.18, 0.0, 0.0),
              1e-15);
  EXPECT_DOUBLE_EQ(plan.predicted_switch_vel.x(), 3.0);  // reported as predicted
}

TEST(LipPlanner, ValidateRejectsBadParameters) {
  const SourceLocation where{"robot.yaml", 12, 3};
  EXPECT_NO_THROW(validate(LipPlannerParams{}, where));
  LipPlannerParams p;
  p.height = 0.0;
  EXPECT_THROW(validate(p, where), InputError);
  p = {};
  p.t_prime.y() = -0.1;
  EXPECT_THROW(validate(p, where), InputError);
  p = {};
  p.limits.y_min = 0.5;  // above y_max
  EXPECT_THROW(validate(p, where), InputError);
}

}  // namespace
}  // namespace pab::planner
