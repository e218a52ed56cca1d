// Goldfarb-Idnani solver against closed forms, the KKT conditions on 10,000
// random problems, and brute-force active-set enumeration.

#include "qp/goldfarb_idnani.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "unit/qp/random_qp.hpp"

namespace pab::qp {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kKktTol = 1e-8;

// Largest violation of the KKT conditions of (qp, solution).
struct KktError {
  double stationarity = 0, equality = 0, inequality = 0, dual = 0, complementarity = 0;
  double worst() const {
    return std::max({stationarity, equality, inequality, dual, complementarity});
  }
};

KktError kkt_error(const test::RandomQp& qp, const Solution& s) {
  KktError e;
  const VectorXd x = s.x();
  const VectorXd lambda = s.equality_multipliers();
  const VectorXd mu = s.inequality_multipliers();
  VectorXd grad = qp.G * x + qp.g;
  if (qp.CE.rows() > 0) grad -= qp.CE.transpose() * lambda;
  if (qp.CI.rows() > 0) grad -= qp.CI.transpose() * mu;
  e.stationarity = grad.lpNorm<Eigen::Infinity>();
  if (qp.CE.rows() > 0) e.equality = (qp.CE * x - qp.ce).lpNorm<Eigen::Infinity>();
  if (qp.CI.rows() > 0) {
    const VectorXd slack = qp.CI * x - qp.ci;
    e.inequality = std::max(0.0, -slack.minCoeff());
    e.dual = std::max(0.0, -mu.minCoeff());
    e.complementarity = slack.cwiseProduct(mu).lpNorm<Eigen::Infinity>();
  }
  return e;
}

// The optimum by enumeration: for every set A of inequalities (with all
// equalities), the equality-constrained minimum x = G^-1 (C_A' nu - g) with
// (C_A G^-1 C_A') nu = b_A + C_A G^-1 g; keep the primal-feasible one whose
// inequality multipliers are >= 0. Independent of the active-set method.
std::optional<VectorXd> brute_force_optimum(const test::RandomQp& qp) {
  const int n = static_cast<int>(qp.G.rows());
  const int me = static_cast<int>(qp.CE.rows());
  const int mi = static_cast<int>(qp.CI.rows());
  const Eigen::LLT<MatrixXd> llt(qp.G);
  MatrixXd C(me + mi, n);
  C << qp.CE, qp.CI;
  VectorXd b(me + mi);
  b << qp.ce, qp.ci;
  const MatrixXd GinvCt = llt.solve(C.transpose());
  const MatrixXd H = C * GinvCt;
  const VectorXd Ginv_g = llt.solve(qp.g);
  const VectorXd rhs = b + C * Ginv_g;
  std::optional<VectorXd> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (unsigned mask = 0; mask < (1u << mi); ++mask) {
    std::vector<int> rows;
    for (int i = 0; i < me; ++i) rows.push_back(i);
    for (int j = 0; j < mi; ++j) {
      if (mask & (1u << j)) rows.push_back(me + j);
    }
    const int m = static_cast<int>(rows.size());
    if (m > n) continue;
    MatrixXd H_A(m, m);
    VectorXd rhs_A(m);
    for (int a = 0; a < m; ++a) {
      rhs_A[a] = rhs[rows[a]];
      for (int c = 0; c < m; ++c) H_A(a, c) = H(rows[a], rows[c]);
    }
    VectorXd nu = VectorXd::Zero(m);
    if (m > 0) {
      const Eigen::FullPivLU<MatrixXd> lu(H_A);
      if (lu.rank() < m) continue;
      nu = lu.solve(rhs_A);
    }
    VectorXd x = -Ginv_g;
    for (int a = 0; a < m; ++a) x += GinvCt.col(rows[a]) * nu[a];
    bool ok = true;
    for (int a = 0; a < m && ok; ++a) ok = rows[a] < me || nu[a] >= -1e-10;
    if (mi > 0) ok = ok && (qp.CI * x - qp.ci).minCoeff() >= -1e-10;
    if (me > 0) ok = ok && (qp.CE * x - qp.ce).lpNorm<Eigen::Infinity>() <= 1e-10;
    if (!ok) continue;
    const double cost = 0.5 * x.dot(qp.G * x) + qp.g.dot(x);
    if (cost < best_cost) {
      best_cost = cost;
      best = x;
    }
  }
  return best;
}

Result solve(GoldfarbIdnaniSolver& solver, const test::RandomQp& qp) {
  return solver.solve(qp.G, qp.g, qp.CE, qp.ce, qp.CI, qp.ci);
}

TEST(GoldfarbIdnani, UnconstrainedMinimumIsMinusGInverseG) {
  GoldfarbIdnaniSolver solver({3, 0, 0});
  MatrixXd G(3, 3);
  G << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const VectorXd g = VectorXd::LinSpaced(3, -1.0, 2.0);
  const Result r = solver.solve(G, g, MatrixXd(0, 3), VectorXd(0), MatrixXd(0, 3), VectorXd(0));
  ASSERT_TRUE(r.optimal());
  const VectorXd expected = -G.ldlt().solve(g);
  EXPECT_LT((r.solution->x() - expected).norm(), 1e-14);
  EXPECT_NEAR(r.solution->objective(), 0.5 * g.dot(expected), 1e-14);
}

TEST(GoldfarbIdnani, ProjectionOntoHalfSpaceAndSimplex) {
  // min 1/2 |x - c|^2 s.t. x1 + x2 + x3 = 1, x >= 0: projection of c onto the
  // probability simplex, closed form for c = (0.8, 0.6, -0.5): (0.6, 0.4, 0).
  GoldfarbIdnaniSolver solver({3, 1, 3});
  const MatrixXd G = MatrixXd::Identity(3, 3);
  const VectorXd c = (VectorXd(3) << 0.8, 0.6, -0.5).finished();
  const Result r = solver.solve(G, -c, MatrixXd::Ones(1, 3), VectorXd::Ones(1),
                                MatrixXd::Identity(3, 3), VectorXd::Zero(3));
  ASSERT_TRUE(r.optimal());
  EXPECT_LT((r.solution->x() - (VectorXd(3) << 0.6, 0.4, 0.0).finished()).norm(), 1e-14);
  // x - c = (-0.2, -0.2, 0.5) = lambda 1 + mu: lambda = -0.2, mu = (0, 0, 0.7).
  EXPECT_NEAR(r.solution->equality_multipliers()[0], -0.2, 1e-14);
  EXPECT_NEAR(r.solution->inequality_multipliers()[2], 0.7, 1e-14);
  ASSERT_EQ(r.solution->active_inequalities().size(), 1u);
  EXPECT_EQ(r.solution->active_inequalities()[0], 2);
}

TEST(GoldfarbIdnani, ReportsBadInputWithoutSolution) {
  GoldfarbIdnaniSolver solver({2, 1, 2});
  const MatrixXd G = MatrixXd::Identity(2, 2);
  const VectorXd g = VectorXd::Zero(2);
  const MatrixXd CE = MatrixXd::Ones(1, 2);
  const VectorXd ce = VectorXd::Ones(1);
  const MatrixXd CI = MatrixXd::Identity(2, 2);
  const VectorXd ci = VectorXd::Zero(2);
  auto expect = [](const Result& r, Status s) {
    EXPECT_EQ(r.status, s) << to_string(r.status);
    EXPECT_EQ(r.solution, nullptr);
  };
  ASSERT_TRUE(solver.solve(G, g, CE, ce, CI, ci).optimal());  // the valid baseline
  MatrixXd indefinite = G;
  indefinite(1, 1) = -1.0;
  expect(solver.solve(indefinite, g, CE, ce, CI, ci), Status::kNotPositiveDefinite);
  MatrixXd singular = G;
  singular(1, 1) = 0.0;
  expect(solver.solve(singular, g, CE, ce, CI, ci), Status::kNotPositiveDefinite);
  MatrixXd asymmetric = G;
  asymmetric(0, 1) = 0.5;
  expect(solver.solve(asymmetric, g, CE, ce, CI, ci), Status::kNotSymmetric);
  expect(solver.solve(MatrixXd::Identity(3, 3), VectorXd::Zero(3), MatrixXd(0, 3), VectorXd(0),
                      MatrixXd(0, 3), VectorXd(0)),
         Status::kSizeMismatch);  // above capacity
  expect(solver.solve(G, VectorXd::Zero(3), CE, ce, CI, ci), Status::kSizeMismatch);
  expect(solver.solve(G, g, CE, VectorXd::Ones(2), CI, ci), Status::kSizeMismatch);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    VectorXd g_bad = g;
    g_bad[1] = bad;
    expect(solver.solve(G, g_bad, CE, ce, CI, ci), Status::kNonFinite);
    MatrixXd CI_bad = CI;
    CI_bad(1, 0) = bad;
    expect(solver.solve(G, g, CE, ce, CI_bad, ci), Status::kNonFinite);
  }
  // x1 >= 1 and x1 <= 0.
  MatrixXd CI_contradiction(2, 2);
  CI_contradiction << 1, 0, -1, 0;
  expect(solver.solve(G, g, CE, ce, CI_contradiction, (VectorXd(2) << 1.0, 0.0).finished()),
         Status::kInfeasible);
  // x1 + x2 = 1 twice is redundant, with different right-hand sides infeasible.
  GoldfarbIdnaniSolver two_equalities({2, 2, 0});
  const MatrixXd CE2 = MatrixXd::Ones(2, 2);
  const Result redundant = two_equalities.solve(G, g, CE2, VectorXd::Ones(2), MatrixXd(0, 2), VectorXd(0));
  ASSERT_TRUE(redundant.optimal());
  EXPECT_LT((redundant.solution->x() - VectorXd::Constant(2, 0.5)).norm(), 1e-15);
  expect(two_equalities.solve(G, g, CE2, (VectorXd(2) << 1.0, 2.0).finished(), MatrixXd(0, 2), VectorXd(0)),
         Status::kInfeasible);
}

// Q diag(1, ..., cond^-1) Q' (eigenvalues log-spaced), Q a fixed orthogonal
// matrix (the QR of sin(1 + i n + j)), symmetrised exactly.
MatrixXd ill_conditioned_hessian(int n, double cond) {
  MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = std::sin(1.0 + i * n + j);
  const MatrixXd Q = M.householderQr().householderQ();
  VectorXd eigenvalues(n);
  for (int i = 0; i < n; ++i) eigenvalues[i] = std::pow(cond, -double(i) / (n - 1));
  const MatrixXd G = Q * eigenvalues.asDiagonal() * Q.transpose();
  return 0.5 * (G + G.transpose());
}

// A positive definite G of condition number 1e6 is accepted (the Cholesky
// pivots fall to ~1e-6 of their diagonal entries, far above kPivotTol) and
// solved to what its conditioning allows: x and lambda within 1e-9 relative
// (cond x n x machine epsilon ~ 1e-9; measured ~5e-12) of Eigen's
// independent solves, stationarity within kKktTol.
TEST(GoldfarbIdnani, SolvesAPositiveDefiniteHessianOfConditionNumber1e6) {
  const int n = 6;
  const MatrixXd G = ill_conditioned_hessian(n, 1e6);
  const Eigen::JacobiSVD<MatrixXd> svd(G);
  const double cond = svd.singularValues()[0] / svd.singularValues()[n - 1];
  ASSERT_NEAR(cond, 1e6, 1e-3 * 1e6);
  const VectorXd g = VectorXd::LinSpaced(n, -1.0, 1.0);
  GoldfarbIdnaniSolver solver({n, 1, 0});

  const Result free = solver.solve(G, g, MatrixXd(0, n), VectorXd(0), MatrixXd(0, n), VectorXd(0));
  ASSERT_EQ(free.status, Status::kOptimal) << to_string(free.status);
  const VectorXd x_free = -G.ldlt().solve(g);
  EXPECT_LT((free.solution->x() - x_free).norm() / x_free.norm(), 1e-9);
  EXPECT_LT((G * free.solution->x() + g).lpNorm<Eigen::Infinity>(), kKktTol);

  // With sum(x) = 1: [G -CE'; CE 0] [x; lambda] = [-g; ce], by full-pivot LU.
  const MatrixXd CE = MatrixXd::Ones(1, n);
  const VectorXd ce = VectorXd::Ones(1);
  const Result constrained = solver.solve(G, g, CE, ce, MatrixXd(0, n), VectorXd(0));
  ASSERT_EQ(constrained.status, Status::kOptimal) << to_string(constrained.status);
  MatrixXd K(n + 1, n + 1);
  K << G, -CE.transpose(), CE, MatrixXd::Zero(1, 1);
  VectorXd rhs(n + 1);
  rhs << -g, ce;
  const VectorXd reference = K.fullPivLu().solve(rhs);
  const Solution& s = *constrained.solution;
  EXPECT_LT((s.x() - reference.head(n)).norm() / reference.head(n).norm(), 1e-9);
  EXPECT_NEAR(s.equality_multipliers()[0], reference[n], 1e-9 * std::abs(reference[n]));
  EXPECT_LT((G * s.x() + g - CE.transpose() * s.equality_multipliers()).lpNorm<Eigen::Infinity>(), kKktTol);
  EXPECT_NEAR(s.x().sum(), 1.0, 1e-14);
}

// G counts as symmetric when |G_ij - G_ji| <= 1e-12 max|G|: rounding in a
// product like J' W J stays ~1e-16 relative, and anything past 1e-12 is a
// wrong input, not noise.
TEST(GoldfarbIdnani, AsymmetryIsRejectedJustAboveTheToleranceAndAcceptedBelow) {
  GoldfarbIdnaniSolver solver({2, 0, 0});
  const VectorXd g = VectorXd::Ones(2);
  auto with_asymmetry = [&](double delta) {
    MatrixXd G(2, 2);
    G << 2.0, 1.0, 1.0 + delta, 2.0;  // max|G| = 2
    return solver.solve(G, g, MatrixXd(0, 2), VectorXd(0), MatrixXd(0, 2), VectorXd(0)).status;
  };
  EXPECT_EQ(with_asymmetry(2.0 * 2e-12), Status::kNotSymmetric);
  EXPECT_EQ(with_asymmetry(2.0 * 1.1e-12), Status::kNotSymmetric);
  EXPECT_EQ(with_asymmetry(2.0 * 0.9e-12), Status::kOptimal);
  EXPECT_EQ(with_asymmetry(2.0 * 5e-13), Status::kOptimal);
}

// Past condition numbers of ~1e10 the stationarity residual outgrows
// kStationarityTol (1e-6 of the terms it sums): such an answer is reported
// inaccurate, without a solution, instead of optimal.
TEST(GoldfarbIdnani, ReportsAnIllConditionedAnswerAsInaccurate) {
  GoldfarbIdnaniSolver solver({2, 1, 0});
  const VectorXd g = VectorXd::LinSpaced(2, -1.0, 1.0);
  for (double cond : {1e11, 1e12}) {
    const Result r = solver.solve(ill_conditioned_hessian(2, cond), g, MatrixXd(0, 2), VectorXd(0), MatrixXd(0, 2),
                                  VectorXd(0));
    EXPECT_EQ(r.status, Status::kInaccurate) << cond << ": " << to_string(r.status);
    EXPECT_EQ(r.solution, nullptr);
  }
  // The same Hessian family at 1e10 still passes, its residual ~2e-7.
  const Result ok = solver.solve(ill_conditioned_hessian(2, 1e10), g, MatrixXd::Ones(1, 2), VectorXd::Ones(1),
                                 MatrixXd(0, 2), VectorXd(0));
  EXPECT_EQ(ok.status, Status::kOptimal) << to_string(ok.status);
}

TEST(GoldfarbIdnani, StopsAtIterationLimit) {
  // Projection of (-1, ..., -1) onto x >= 0: ten constraints to add, x = 0.
  const int n = 10;
  GoldfarbIdnaniSolver solver({n, 0, n});
  const MatrixXd G = MatrixXd::Identity(n, n);
  const VectorXd g = VectorXd::Ones(n);
  const MatrixXd CI = MatrixXd::Identity(n, n);
  const VectorXd ci = VectorXd::Zero(n);
  const Result full = solver.solve(G, g, MatrixXd(0, n), VectorXd(0), CI, ci);
  ASSERT_TRUE(full.optimal());
  EXPECT_EQ(full.iterations, n);
  EXPECT_LT(full.solution->x().norm(), 1e-15);
  solver.set_max_iterations(n - 1);
  const Result limited = solver.solve(G, g, MatrixXd(0, n), VectorXd(0), CI, ci);
  EXPECT_EQ(limited.status, Status::kMaxIterations);
  EXPECT_EQ(limited.solution, nullptr);
}

// Sparse constraints and a diagonal Hessian leave exact zeros in J' n; a
// rotation that only flips a sign must still be applied (a past bug: the
// active set drifted off its constraints). 2,000 such problems.
TEST(GoldfarbIdnani, SparseProblemsWithStructuralZerosMeetKkt) {
  test::RandomQpGenerator gen(99);
  GoldfarbIdnaniSolver solver({30, 6, 40});
  int failures = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = gen.uniform_int(2, 30);
    const int me = gen.uniform_int(0, std::min(6, n / 2));
    const int mi = gen.uniform_int(1, 40);
    const test::RandomQp qp = gen.feasible(n, me, mi, 0.3);
    const Result r = solve(solver, qp);
    // Every problem is feasible by construction (x* meets every constraint)
    // with a positive diagonal G, so it has a unique optimum: anything else
    // fails, dependent equalities from the zeroed rows included.
    if (!r.optimal()) {
      if (++failures <= 10) ADD_FAILURE() << "trial " << trial << ": not optimal (status " << static_cast<int>(r.status) << ")";
      continue;
    }
    const double kkt = kkt_error(qp, *r.solution).worst();
    if (!(kkt <= kKktTol) && ++failures <= 10) {
      ADD_FAILURE() << "trial " << trial << ": KKT error " << kkt;
    }
  }
  EXPECT_EQ(failures, 0);
}

// 10,000 problems up to 40 variables, 10 equalities, 60 inequalities, a third
// infeasible by construction. Problems with <= 10 inequalities (40 % of them)
// are also enumerated by brute force.
TEST(GoldfarbIdnani, RandomProblemsMeetKktAndMatchEnumeration) {
  test::RandomQpGenerator gen(20180501);
  GoldfarbIdnaniSolver solver({40, 10, 60});
  int feasible = 0, infeasible = 0, enumerated = 0, failures = 0;
  double worst_kkt = 0, worst_brute = 0, worst_star = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const int n = gen.uniform_int(1, 40);
    const int me = gen.uniform_int(0, std::min(10, n - 1));
    const int mi = gen.uniform_int(0, 9) < 4 ? gen.uniform_int(1, 10) : gen.uniform_int(11, 60);
    const bool make_infeasible = trial % 3 == 0;
    const test::RandomQp qp = make_infeasible ? gen.infeasible(n, me, mi) : gen.feasible(n, me, mi);
    const Result r = solve(solver, qp);
    const bool enumerate = mi <= 10;
    std::optional<VectorXd> brute;
    if (enumerate) {
      ++enumerated;
      brute = brute_force_optimum(qp);
    }
    auto fail = [&](const char* what, double value) {
      if (++failures <= 10) {
        ADD_FAILURE() << "trial " << trial << " (n " << n << ", me " << me << ", mi " << mi
                      << "): " << what << " " << value << ", status " << to_string(r.status);
      }
    };
    if (!qp.feasible) {
      ++infeasible;
      if (r.status != Status::kInfeasible || r.solution) fail("infeasible not detected", 0);
      if (enumerate && brute) fail("enumeration found a point in an infeasible problem", 0);
      continue;
    }
    ++feasible;
    if (!r.optimal()) {
      fail("feasible problem not solved", 0);
      continue;
    }
    if (!r.solution->x().allFinite()) fail("non-finite solution", 0);
    const double kkt = kkt_error(qp, *r.solution).worst();
    worst_kkt = std::max(worst_kkt, kkt);
    if (!(kkt <= kKktTol)) fail("KKT error", kkt);
    // The constructed optimum; the Hessian's condition number (<= ~40) bounds
    // how far the unique minimiser can move for a KKT residual of 1e-8.
    const double star = (r.solution->x() - qp.x_star).lpNorm<Eigen::Infinity>();
    worst_star = std::max(worst_star, star);
    if (!(star <= 1e-6)) fail("distance to constructed optimum", star);
    if (enumerate) {
      if (!brute) {
        fail("enumeration found no optimum", 0);
        continue;
      }
      const double diff = (r.solution->x() - *brute).lpNorm<Eigen::Infinity>();
      worst_brute = std::max(worst_brute, diff);
      if (!(diff <= 1e-8)) fail("difference to enumeration", diff);
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(feasible, 6000);
  EXPECT_GT(infeasible, 3000);
  EXPECT_GT(enumerated, 3000);
  std::printf("feasible %d, infeasible %d, enumerated %d; worst KKT %.3g, worst vs enumeration %.3g, "
              "worst vs constructed optimum %.3g\n",
              feasible, infeasible, enumerated, worst_kkt, worst_brute, worst_star);
}

}  // namespace
}  // namespace pab::qp
