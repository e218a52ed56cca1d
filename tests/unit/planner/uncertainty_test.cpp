// Uncertainty analysis (paper Eq. 19-30): the bounds hold on random and
// adversarial samples, the paper's qualitative result, and long LIP runs.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <random>

#include "planner/lip_planner.hpp"
#include "planner/matrix2.hpp"
#include "planner/uncertainty.hpp"

namespace pab::planner {
namespace {

UncertaintyParams tableI(double kappa) {
  UncertaintyParams p;  // h 0.89, t' 0.18, T 0.33, L 0.4
  p.kappa = kappa;
  return p;
}

double lambdaMax(const Eigen::Matrix2d& S) {
  return symmetricEigenvalues2(S)(1);
}

TEST(Uncertainty, TableIIsStableWithPositiveA) {
  for (double kappa : {0.12, 0.09}) {  // x and y of Table I
    const UncertaintyAnalysis an = analyzeUncertainty(tableI(kappa));
    EXPECT_TRUE(an.stable());
    EXPECT_GT(an.a, 0.0);
    // Q = I, so a = -lambda_max(-I) = 1 (Eq. 27 evaluated, not assumed).
    EXPECT_NEAR(an.a, 1.0, 1e-10);
    const Eigen::Matrix2d residual =
        an.map.A_cc.transpose() * an.P * an.map.A_cc - an.P + Eigen::Matrix2d::Identity();
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(Uncertainty, UnstableParametersAreReportedUnstable) {
  UncertaintyParams p = tableI(0.09);
  p.step_period = 0.40;  // > 2 t': the oscillating eigenvalue leaves the unit circle
  const UncertaintyAnalysis an = analyzeUncertainty(p);
  EXPECT_GT(an.spectral_radius, 1.0);
  EXPECT_FALSE(an.P_positive_definite);
  EXPECT_FALSE(an.stable());
}

TEST(Uncertainty, PaperResultLargeErrorsBallOutsideSmallErrorsBallInside) {
  for (double kappa : {0.09, 0.12}) {
    const UncertaintyAnalysis an = analyzeUncertainty(tableI(kappa));
    const double feasible = an.feasible.inscribedRadius();
    // Independent: distance from the origin to the line kappa x + coth(w t')/w v = L.
    const double omega = std::sqrt(9.81 / 0.89);
    const double s1 = 1.0 / (std::tanh(omega * 0.18) * omega);
    EXPECT_NEAR(feasible, 0.4 / std::hypot(kappa, s1), 1e-12);
    EXPECT_LE(an.feasible.recursive_inscribed_radius, feasible + 1e-15);

    const BallBounds before = ballBounds(an, kPaperErrorsBefore);  // 0.03 / 0.045
    const BallBounds after = ballBounds(an, kPaperErrorsAfter);    // 0.002 / 0.015
    std::cout << "kappa " << kappa << ": feasible radius " << feasible << ", ball 0.03/0.045 "
              << before.radius << ", ball 0.002/0.015 " << after.radius << "\n";
    EXPECT_GT(before.radius, feasible);
    EXPECT_LT(after.radius, an.feasible.recursive_inscribed_radius);
    // Eq. 30 is the positive root of -a r^2 + 2 b r + c.
    EXPECT_NEAR(lyapunovDifferenceBound(after, after.radius), 0.0, 1e-12);
  }
}

// Eq. 28-30's values at Table I's lateral kappa (0.09), computed apart from
// this library from the paper's equations (plain Python, 2026-12-21: P as the
// series sum over k of (A_cc')^k A_cc^k, 2000 terms; b and c from the induced
// 2-norms of Eq. 28 and of every term of zeta' P zeta, Eq. 29). The Monte
// Carlo test below only shows the bounds hold, which an overestimate passes.
TEST(Uncertainty, BallTermsMatchAnIndependentEvaluationOfEq28To30) {
  const UncertaintyAnalysis an = analyzeUncertainty(tableI(0.09));
  struct Expected {
    ErrorBounds errors;
    double b, c, radius;
  };
  for (const Expected& e : {Expected{kPaperErrorsBefore, 0.9078301, 0.8128528, 2.187286},
                            Expected{kPaperErrorsAfter, 0.193701, 0.03700551, 0.4666947}}) {
    const BallBounds ball = ballBounds(an, e.errors);
    EXPECT_NEAR(ball.a, 1.0, 1e-9);
    EXPECT_NEAR(ball.b, e.b, 1e-6 * e.b) << e.errors.delta_max;
    EXPECT_NEAR(ball.c, e.c, 1e-6 * e.c) << e.errors.delta_max;
    EXPECT_NEAR(ball.radius, e.radius, 1e-6 * e.radius) << e.errors.delta_max;
  }
  // The feasible strips of both readings of the 0.4 m limit (the same
  // evaluation): the reach from the CoM, and the foot-to-foot step.
  EXPECT_NEAR(an.feasible.inscribedRadius(), 0.7020106, 1e-6);
  EXPECT_NEAR(an.feasible.foot_to_foot_row(0), 0.2085823, 1e-6);
  EXPECT_NEAR(an.feasible.foot_to_foot_row(1), 1.2206050, 1e-6);
  EXPECT_NEAR(an.feasible.foot_to_foot_inscribed_radius, 0.3230239, 1e-6);
}

// Uniform in the disc of radius r (boundary included with probability `edge`).
Eigen::Vector2d sampleDisc(std::mt19937_64& rng, double r, double edge) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double angle = 2.0 * M_PI * u(rng);
  const double rho = u(rng) < edge ? r : r * std::sqrt(u(rng));
  return {rho * std::cos(angle), rho * std::sin(angle)};
}

double sampleInterval(std::mt19937_64& rng, double m, double edge) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double sign = u(rng) < 0.5 ? -1.0 : 1.0;
  return sign * (u(rng) < edge ? m : m * u(rng));
}

struct MonteCarloResult {
  int bound_violations = 0;
  int outside_ball = 0;
  int increase_outside_ball = 0;
  double max_ratio = -1e300;  // max over samples of dV / bound where bound > 0
};

MonteCarloResult monteCarlo(const UncertaintyAnalysis& an, const ErrorBounds& e,
                            const BallBounds& claimed, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius(0.0, 4.0 * claimed.radius);
  MonteCarloResult r;
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector2d x = sampleDisc(rng, radius(rng), 0.0);
    const Eigen::Vector2d d0 = sampleDisc(rng, e.delta_max, 0.3);
    const Eigen::Vector2d d1 = sampleDisc(rng, e.delta_max, 0.3);
    const double e0 = sampleInterval(rng, e.eta_max, 0.3);
    const double e1 = sampleInterval(rng, e.eta_max, 0.3);
    // Two steps of the continuous LIP about the planned foot (propagateLip,
    // not the library's step map), then V = x' P x before and after.
    const double omega = std::sqrt(an.params.gravity / an.params.height);
    const auto step = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& delta, double eta) {
      const double p = an.map.K.dot(from + delta) + eta;
      const LipState next = propagateLip({{from(0), 0.0}, {from(1), 0.0}}, {p, 0.0}, omega, an.params.step_period);
      return Eigen::Vector2d(next.position.x(), next.velocity.x());
    };
    const Eigen::Vector2d x2 = step(step(x, d0, e0), d1, e1);
    const double dv = x2.dot(an.P * x2) - x.dot(an.P * x);
    EXPECT_NEAR(dv, lyapunovDifference(an, x, d0, d1, e0, e1), 1e-9 * (1.0 + x.squaredNorm()));
    const double bound = lyapunovDifferenceBound(claimed, x.norm());
    if (dv > bound + 1e-12 * (1.0 + std::abs(bound))) ++r.bound_violations;
    if (bound > 0.0) r.max_ratio = std::max(r.max_ratio, dv / bound);
    if (x.norm() > claimed.radius) {
      ++r.outside_ball;
      if (dv >= 0.0) ++r.increase_outside_ball;
    }
  }
  return r;
}

TEST(Uncertainty, MonteCarloTwoStepDifferenceNeverExceedsEq23) {
  const UncertaintyAnalysis an = analyzeUncertainty(tableI(0.09));
  std::uint64_t seed = 20180101;
  for (const ErrorBounds& e : {kPaperErrorsBefore, kPaperErrorsAfter}) {
    const BallBounds ball = ballBounds(an, e);
    const MonteCarloResult r = monteCarlo(an, e, ball, 100000, seed++);
    std::cout << "delta " << e.delta_max << " eta " << e.eta_max << ": " << r.outside_ball
              << " of 100000 states outside the ball, max dV/bound inside " << r.max_ratio
              << "\n";
    EXPECT_EQ(r.bound_violations, 0);
    EXPECT_GT(r.outside_ball, 50000);  // the "outside" claim is exercised
    EXPECT_EQ(r.increase_outside_ball, 0);

    // The check has teeth: a quarter of b and c is not a valid bound.
    BallBounds too_small = ball;
    too_small.b *= 0.25;
    too_small.c *= 0.25;
    EXPECT_GT(monteCarlo(an, e, too_small, 100000, seed++).bound_violations, 0);
  }
}

// The planner closing the loop on the continuous LIP (propagateLip over T about
// the planned foot), with errors inside the bounds. Returns the largest
// V(x_{2k}) / V* where V* bounds an invariant set of the two-step map:
// outside the ball V decreases; from inside it, V(x'') <= (|P^1/2 A_cc| r + sqrt c)^2.
struct LipRun {
  double max_level_ratio = 0.0;  // max V(x_2k) / V*
  double max_state_norm = 0.0;
  double max_step = 0.0;  // max |p - x| [m]
  int steps_over_limit = 0;
  bool diverged = false;
};

enum class ErrorPolicy { Random, Adversarial };

LipRun runLip(const UncertaintyAnalysis& an, const ErrorBounds& e, ErrorPolicy policy,
              int steps, std::optional<double> clip_step, std::uint64_t seed) {
  const StepMap& m = an.map;
  const BallBounds ball = ballBounds(an, e);
  const Eigen::Matrix2d AtPA = m.A_cc.transpose() * an.P * m.A_cc;
  const double level = std::max(lambdaMax(an.P) * ball.radius * ball.radius,
                                std::pow(std::sqrt(lambdaMax(AtPA)) * ball.radius +
                                             std::sqrt(ball.c), 2));
  const double omega = std::sqrt(an.params.gravity / an.params.height);
  std::mt19937_64 rng(seed);

  LipRun run;
  Eigen::Vector2d x{0.1, 0.3};  // [m, m/s], inside V <= V*
  for (int k = 0; k < steps; ++k) {
    if (k % 2 == 0) run.max_level_ratio = std::max(run.max_level_ratio, x.dot(an.P * x) / level);
    run.max_state_norm = std::max(run.max_state_norm, x.norm());
    if (!std::isfinite(x.norm()) || x.norm() > 1e3) {
      run.diverged = true;
      break;
    }
    Eigen::Vector2d delta;
    double eta;
    if (policy == ErrorPolicy::Random) {
      delta = sampleDisc(rng, e.delta_max, 0.0);
      eta = sampleInterval(rng, e.eta_max, 0.0);
    } else {
      // Greedy: push the next state outward in the P metric.
      const Eigen::Vector2d push = an.P * (m.A_c * x);
      const Eigen::Vector2d dir = (m.B * m.K).transpose() * push;
      delta = dir.norm() > 0.0 ? Eigen::Vector2d(e.delta_max * dir.normalized())
                               : Eigen::Vector2d::Zero();
      eta = m.B.dot(push) >= 0.0 ? e.eta_max : -e.eta_max;
    }
    double p = m.K.dot(x + delta) + eta;
    const double step = std::abs(p - x(0));
    run.max_step = std::max(run.max_step, step);
    if (step > an.params.step_limit) ++run.steps_over_limit;
    if (clip_step) p = x(0) + std::clamp(p - x(0), -*clip_step, *clip_step);
    const LipState next = propagateLip({{x(0), 0.0}, {x(1), 0.0}}, {p, 0.0}, omega,
                                       an.params.step_period);
    x = {next.position.x(), next.velocity.x()};
  }
  return run;
}

TEST(Uncertainty, LipSteppingStaysBoundedWithSmallErrors) {
  const UncertaintyAnalysis an = analyzeUncertainty(tableI(0.09));
  for (ErrorPolicy policy : {ErrorPolicy::Random, ErrorPolicy::Adversarial}) {
    const LipRun run = runLip(an, kPaperErrorsAfter, policy, 1000, std::nullopt, 7);
    std::cout << (policy == ErrorPolicy::Random ? "random" : "adversarial")
              << " 0.002/0.015: max V/V* " << run.max_level_ratio << ", max |x| "
              << run.max_state_norm << ", max step " << run.max_step << " m, steps over "
              << an.params.step_limit << " m: " << run.steps_over_limit << "\n";
    EXPECT_FALSE(run.diverged);
    EXPECT_LE(run.max_level_ratio, 1.0 + 1e-12);
    EXPECT_EQ(run.steps_over_limit, 0);  // the small ball lies in the feasible strip
  }
}

TEST(Uncertainty, LipSteppingWithLargeErrors) {
  // Eq. 23 still bounds the unconstrained loop (the ball is just bigger), but
  // the adversarial errors then ask for steps beyond the 0.4 m limit; with the
  // limit enforced, the state leaves the feasible set.
  const UncertaintyAnalysis an = analyzeUncertainty(tableI(0.09));
  const LipRun free = runLip(an, kPaperErrorsBefore, ErrorPolicy::Adversarial, 1000,
                             std::nullopt, 11);
  EXPECT_FALSE(free.diverged);
  EXPECT_LE(free.max_level_ratio, 1.0 + 1e-12);
  const LipRun clipped = runLip(an, kPaperErrorsBefore, ErrorPolicy::Adversarial, 1000,
                                an.params.step_limit, 11);
  const LipRun random = runLip(an, kPaperErrorsBefore, ErrorPolicy::Random, 1000,
                               an.params.step_limit, 11);
  std::cout << "0.03/0.045 adversarial, no limit: max |x| " << free.max_state_norm
            << ", max step " << free.max_step << " m, " << free.steps_over_limit
            << " steps over the limit\n"
            << "0.03/0.045 adversarial, 0.4 m limit: diverged " << clipped.diverged
            << ", max |x| " << clipped.max_state_norm << "\n"
            << "0.03/0.045 random, 0.4 m limit: diverged " << random.diverged << ", max |x| "
            << random.max_state_norm << ", max step " << random.max_step << " m\n";
  EXPECT_GT(free.steps_over_limit, 0);  // the ball is not inside the feasible set
  // With the steps clipped at the limit, the planner still asks for steps
  // beyond it, and the state, adversarial or random, leaves the feasible set
  // (the states from which every step is within reach): on the LIP, what
  // case 1's fall is.
  const double feasible = an.feasible.recursive_inscribed_radius;
  EXPECT_GT(clipped.steps_over_limit, 0);
  EXPECT_GT(random.steps_over_limit, 0);
  EXPECT_GT(clipped.max_state_norm, feasible);
  EXPECT_GT(random.max_state_norm, feasible);
}

}  // namespace
}  // namespace pab::planner
