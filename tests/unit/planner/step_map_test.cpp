// Step map (Eq. 12-18) against the closed-form LIP, and the Lyapunov solve
// against Smith's series.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "planner/discrete_lyapunov.hpp"
#include "planner/lip_planner.hpp"
#include "planner/matrix2.hpp"
#include "planner/step_map.hpp"

namespace pab::planner {
namespace {

const double kOmega = std::sqrt(9.81 / 0.89);  // facts file

TEST(StepMap, OneStepEqualsTheLipFlowAroundThePlannedFoot) {
  const StepMap map = makeStepMap({kOmega, 0.18, 0.09, 0.33});
  const Eigen::Vector2d x{0.07, -0.21};
  // Eq. 16 through the planner's own function, then the LIP flow over T.
  const double p = velocityReversalLanding(x(0), x(1), kOmega, 0.18, 0.09, 0.0);
  EXPECT_NEAR(map.K.dot(x), p, 1e-15);
  const LipState next = propagateLip({{x(0), 0.0}, {x(1), 0.0}}, {p, 0.0}, kOmega, 0.33);
  const Eigen::Vector2d by_map = map.A_c * x;  // A + BK: Eq. 17, not Eq. 24's A - BK
  EXPECT_NEAR(by_map(0), next.position.x(), 1e-14);
  EXPECT_NEAR(by_map(1), next.velocity.x(), 1e-14);
  const Eigen::Vector2d wrong_sign = (map.A - map.B * map.K) * x;
  EXPECT_GT((wrong_sign - by_map).norm(), 0.1);
}

TEST(StepMap, StepPeriodOfTwiceTPrimeReversesAPureVelocityState) {
  // With T = 2 t' the motion about the planned foot is time-symmetric around
  // t': from (0, v) the CoM returns to 0 with velocity -v, for any kappa. So
  // (0, 1) is an eigenvector with eigenvalue -1 and T < 2 t' is necessary.
  for (double kappa : {0.0, 0.09, 0.12}) {
    const StepMap map = makeStepMap({kOmega, 0.18, kappa, 0.36});
    const Eigen::Vector2d e = map.A_c * Eigen::Vector2d(0.0, 1.0);
    EXPECT_NEAR(e(0), 0.0, 1e-12);
    EXPECT_NEAR(e(1), -1.0, 1e-12);
  }
}

TEST(StepMap, EigenvaluesAtTheSwingPeriodMatchTheFactsFile) {
  // Facts file: h = 0.89, t' = 0.18, kappa = 0.12, T = 0.33 -> |lambda| ~ 0.91, 0.81.
  const StepMap map = makeStepMap({kOmega, 0.18, 0.12, 0.33});
  // Independent route: roots of lambda^2 - tr lambda + det.
  const double tr = map.A_c.trace(), det = map.A_c.determinant();
  const double disc = tr * tr - 4.0 * det;
  ASSERT_GT(disc, 0.0);
  const double l1 = 0.5 * (tr + std::sqrt(disc)), l2 = 0.5 * (tr - std::sqrt(disc));
  EXPECT_NEAR(std::abs(l1), 0.91, 0.005);
  EXPECT_NEAR(std::abs(l2), 0.81, 0.005);
  EXPECT_LT(l2, 0.0);  // the oscillating mode: the velocity reverses every step
  // Second algorithm: power iteration on A_c (largest |lambda|) and on its inverse.
  auto powerIteration = [](const Eigen::Matrix2d& M) {
    Eigen::Vector2d v(1.0, 0.3);
    double lambda = 0.0;
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector2d w = M * v;
      lambda = v.dot(w) / v.dot(v);
      v = w.normalized();
    }
    return lambda;
  };
  EXPECT_NEAR(powerIteration(map.A_c), l1, 1e-10);
  EXPECT_NEAR(1.0 / powerIteration(map.A_c.inverse()), l2, 1e-10);
  const Eigen::Vector2cd ev = eigenvalues2(map.A_c);  // what the analysis reports
  EXPECT_NEAR(ev(0).real(), l1, 1e-12);
  EXPECT_NEAR(ev(1).real(), l2, 1e-12);
}

TEST(Matrix2, ClosedFormSpectraOnHandWorkedMatrices) {
  Eigen::Matrix2d rot;  // 0.5 * rotation by 60 degrees: 0.25 +- 0.433 i
  rot << 0.25, -std::sqrt(3.0) / 4.0, std::sqrt(3.0) / 4.0, 0.25;
  const Eigen::Vector2cd ev = eigenvalues2(rot);
  EXPECT_NEAR(std::abs(ev(0)), 0.5, 1e-15);
  EXPECT_NEAR(ev(0).imag(), std::sqrt(3.0) / 4.0, 1e-15);
  Eigen::Matrix2d S;  // eigenvalues 1 and 3
  S << 2.0, 1.0, 1.0, 2.0;
  EXPECT_NEAR(symmetricEigenvalues2(S)(0), 1.0, 1e-15);
  EXPECT_NEAR(symmetricEigenvalues2(S)(1), 3.0, 1e-15);
  Eigen::Matrix2d M;  // singular values 3 and 2
  M << 0.0, 3.0, 2.0, 0.0;
  EXPECT_NEAR(spectralNorm(M), 3.0, 1e-15);
  EXPECT_NEAR(spectralNorm(Eigen::Vector2d(3.0, 4.0)), 5.0, 1e-15);
}

// Smith's series P = sum_k (A')^k Q A^k, the second algorithm for the solve.
Eigen::Matrix2d smithSeries(const Eigen::Matrix2d& A, const Eigen::Matrix2d& Q) {
  Eigen::Matrix2d P = Q, term = Q;
  for (int k = 0; k < 20000; ++k) {
    term = A.transpose() * term * A;
    P += term;
    if (term.norm() < 1e-18) break;
  }
  return P;
}

TEST(DiscreteLyapunov, SolvesTheEquationAndAgreesWithSmithSeries) {
  for (double kappa : {0.09, 0.12}) {
    const StepMap map = makeStepMap({kOmega, 0.18, kappa, 0.33});
    const Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d P = solveDiscreteLyapunov(map.A_cc, Q);
    const Eigen::Matrix2d residual = map.A_cc.transpose() * P * map.A_cc - P + Q;
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((P - smithSeries(map.A_cc, Q)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_GT(P(0, 0), 0.0);  // Sylvester: P > 0
    EXPECT_GT(P.determinant(), 0.0);
  }
  // A non-symmetric, non-normal case with a non-identity Q.
  Eigen::Matrix2d A;
  A << 0.5, 0.9, -0.1, 0.3;
  Eigen::Matrix2d Q;
  Q << 2.0, 0.3, 0.3, 1.0;
  const Eigen::Matrix2d P = solveDiscreteLyapunov(A, Q);
  EXPECT_LT((A.transpose() * P * A - P + Q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((P - smithSeries(A, Q)).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace pab::planner
