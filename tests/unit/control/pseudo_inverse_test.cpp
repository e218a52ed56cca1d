// PseudoInverse against an independent reference: the pseudo-inverse from
// Eigen's BDCSVD (a different SVD algorithm from the JacobiSVD fallback),
// truncated at the same threshold, and the Moore-Penrose conditions. Covers
// the Gram path (well conditioned), the SVD fallback (rank-deficient, a
// singular value near the threshold) and wide, square and tall shapes.

#include "control/pseudo_inverse.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

Eigen::MatrixXd referencePinv(const Eigen::MatrixXd& A, double threshold, int* rank) {
  Eigen::BDCSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::VectorXd inverse = svd.singularValues();
  *rank = 0;
  for (Eigen::Index i = 0; i < inverse.size(); ++i) {
    const bool kept = inverse[i] > threshold;
    *rank += kept ? 1 : 0;
    inverse[i] = kept ? 1.0 / inverse[i] : 0.0;
  }
  return svd.matrixV() * inverse.asDiagonal() * svd.matrixU().transpose();
}

// A matrix with the given singular values and random singular vectors.
Eigen::MatrixXd withSingularValues(int rows, int cols, const Eigen::VectorXd& sigma, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  auto random = [&](int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = normal(rng);
    return M;
  };
  const Eigen::MatrixXd U = Eigen::HouseholderQR<Eigen::MatrixXd>(random(rows, rows)).householderQ();
  const Eigen::MatrixXd V = Eigen::HouseholderQR<Eigen::MatrixXd>(random(cols, cols)).householderQ();
  const int k = std::min(rows, cols);
  return U.leftCols(k) * sigma.asDiagonal() * V.leftCols(k).transpose();
}

struct Case {
  const char* name;
  int rows, cols;
  std::vector<double> sigma;  // largest first
  double threshold;
  bool expect_svd;
  // Relative to the result's norm: rounding, about eps times the squared
  // condition number on the Gram path.
  double tolerance = 1e-9;
};

class PseudoInverseCases : public ::testing::TestWithParam<Case> {};

TEST_P(PseudoInverseCases, MatchesATruncatedBdcsvdAndTheMoorePenroseConditions) {
  const Case& c = GetParam();
  std::mt19937 rng(7);
  const Eigen::VectorXd sigma = Eigen::Map<const Eigen::VectorXd>(c.sigma.data(), static_cast<Eigen::Index>(c.sigma.size()));
  PseudoInverse pinv(c.rows, c.cols);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd A = withSingularValues(c.rows, c.cols, sigma, rng);
    int expected_rank = 0;
    const Eigen::MatrixXd expected = referencePinv(A, c.threshold, &expected_rank);
    const int rank = pinv.compute(A, c.threshold);
    const Eigen::MatrixXd& P = pinv.result();
    EXPECT_EQ(pinv.lastUsedSvd(), c.expect_svd) << c.name;
    EXPECT_EQ(rank, expected_rank) << c.name;
    const double scale = expected.norm();
    EXPECT_LT((P - expected).norm(), c.tolerance * scale) << c.name << " trial " << trial;
    EXPECT_LT((pinv.singularValues() - Eigen::BDCSVD<Eigen::MatrixXd>(A).singularValues()).norm(),
              1e-9 * sigma[0])
        << c.name;
    if (rank == std::min(c.rows, c.cols)) {
      // Moore-Penrose: A P A = A, P A P = P, A P and P A symmetric.
      const double mp = std::max(1e-10, c.tolerance);
      EXPECT_LT((A * P * A - A).norm(), mp * A.norm()) << c.name;
      EXPECT_LT((P * A * P - P).norm(), mp * P.norm()) << c.name;
      EXPECT_LT((A * P - (A * P).transpose()).norm(), 10 * mp) << c.name;
      EXPECT_LT((P * A - (P * A).transpose()).norm(), 10 * mp) << c.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, PseudoInverseCases,
    ::testing::Values(
        // The stance IK's shapes: contact Jacobians of one and two point feet.
        Case{"wide_3x12", 3, 12, {2.5, 1.1, 0.3}, 1e-7, false},
        Case{"wide_6x12", 6, 12, {3.0, 2.0, 1.0, 0.5, 0.2, 0.05}, 1e-5, false},
        Case{"square_3x3", 3, 3, {1.0, 0.4, 0.1}, 1e-7, false},
        Case{"tall_8x5", 8, 5, {4.0, 2.0, 1.0, 0.5, 0.25}, 1e-7, false},
        // Rank-deficient: an exactly zero singular value goes to the SVD,
        // which drops it.
        Case{"wide_rank_deficient", 6, 12, {3.0, 2.0, 1.0, 0.5, 0.2, 0.0}, 1e-5, true},
        Case{"square_singular_leg", 3, 3, {1.0, 0.4, 0.0}, 1e-7, true},
        // A singular value near the threshold: the SVD decides, either way.
        Case{"just_above_threshold", 3, 12, {1.0, 0.5, 3e-5}, 1e-5, true},
        Case{"just_below_threshold", 3, 12, {1.0, 0.5, 0.8e-5}, 1e-5, true},
        // The Gram path's limit: A's condition number 2e4 (the Gram's 4e8)
        // still takes it, to about eps * 4e8 relative; 5e4 (2.5e9) does not.
        Case{"gram_limit", 3, 12, {1.0, 0.5, 5e-5}, 1e-7, false, 1e-6},
        Case{"past_the_gram_limit", 3, 12, {1.0, 0.5, 2e-5}, 1e-7, true},
        // Ill-conditioned beyond what squaring keeps accurate.
        Case{"ill_conditioned", 3, 12, {1.0, 0.5, 1e-6}, 1e-9, true}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(PseudoInverse, NeitherPathAllocates) {
  std::mt19937 rng(3);
  PseudoInverse pinv(6, 12);
  const Eigen::MatrixXd good = withSingularValues(6, 12, Eigen::VectorXd::LinSpaced(6, 3.0, 0.5), rng);
  Eigen::VectorXd sigma = Eigen::VectorXd::LinSpaced(6, 3.0, 0.5);
  sigma[5] = 0.0;
  const Eigen::MatrixXd singular = withSingularValues(6, 12, sigma, rng);
  pinv.compute(good, 1e-5);  // first use of each path outside the count
  pinv.compute(singular, 1e-5);
  test::AllocationCounter counter;
  pinv.compute(good, 1e-5);
  EXPECT_FALSE(pinv.lastUsedSvd());
  EXPECT_EQ(counter.count(), 0) << "Gram path";
  counter.reset();
  pinv.compute(singular, 1e-5);
  EXPECT_TRUE(pinv.lastUsedSvd());
  EXPECT_EQ(counter.count(), 0) << "SVD path";
}

TEST(PseudoInverse, AMatrixOfAnotherSizeIsRefused) {
  PseudoInverse pinv(3, 12);
  EXPECT_THROW(pinv.compute(Eigen::MatrixXd::Identity(13, 13), 1e-7), std::invalid_argument);
  EXPECT_THROW(pinv.compute(Eigen::MatrixXd::Identity(3, 6), 1e-7), std::invalid_argument);
}

Eigen::MatrixXd gaussian(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = normal(rng);
  return M;
}

// The exact form of the Gram path's conditions, on A's singular values from
// an independent SVD: sigma_min^2 > 1e-9 sigma_max^2 and sigma_min > 10 t.
bool exactTestAccepts(const Eigen::MatrixXd& A, double threshold) {
  const Eigen::VectorXd s = Eigen::BDCSVD<Eigen::MatrixXd>(A).singularValues();
  const double lo = s[s.size() - 1], hi = s[0];
  return lo * lo > 1e-9 * hi * hi && lo > 10.0 * threshold;
}

// Random Gaussian matrices of the stance IK's shapes (and the tall
// transpose): well conditioned, so the Gram path, to about eps cond(A)^2.
TEST(PseudoInverse, RandomWellConditionedMatricesMatchTheReference) {
  std::mt19937 rng(11);
  for (const auto& [rows, cols] : {std::pair{3, 12}, std::pair{6, 12}, std::pair{12, 3}, std::pair{12, 6}}) {
    PseudoInverse pinv(rows, cols);
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::MatrixXd A = gaussian(rows, cols, rng) * std::pow(10.0, trial % 5 - 2);  // scales 1e-2 .. 1e2
      int expected_rank = 0;
      const Eigen::MatrixXd expected = referencePinv(A, 1e-7, &expected_rank);
      const Eigen::VectorXd s = Eigen::BDCSVD<Eigen::MatrixXd>(A).singularValues();
      const double cond = s[0] / s[s.size() - 1];
      ASSERT_EQ(pinv.compute(A, 1e-7), std::min(rows, cols)) << rows << "x" << cols << " trial " << trial;
      EXPECT_FALSE(pinv.lastUsedSvd()) << rows << "x" << cols << " trial " << trial << " cond " << cond;
      EXPECT_LT((pinv.result() - expected).norm(), 50.0 * std::numeric_limits<double>::epsilon() * cond * cond * expected.norm())
          << rows << "x" << cols << " trial " << trial << " cond " << cond;
      EXPECT_LT((pinv.singularValues() - s).norm(), 1e-12 * s[0] * cond) << rows << "x" << cols;
    }
  }
}

// The conditioning test's boundary, found by bisection on the smallest
// singular value (the others fixed): the smallest one accepted still meets
// the exact test, is accurate to the stated bound, and lies within the
// bounds' worst-case slack (k^0.75 on cond(A)) of the exact limit.
TEST(PseudoInverse, TheConditioningBoundaryIsSafeAndNotFarFromTheExactOne) {
  std::mt19937 rng(5);
  for (const auto& [rows, cols] : {std::pair{3, 12}, std::pair{6, 12}, std::pair{12, 3}}) {
    const int k = std::min(rows, cols);
    PseudoInverse pinv(rows, cols);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd sigma = Eigen::VectorXd::LinSpaced(k, 2.0, 0.5);
      const double exact_limit = std::sqrt(1e-9) * sigma[0];  // sigma_min at cond(G) = 1e9
      const Eigen::MatrixXd basis = withSingularValues(rows, cols, Eigen::VectorXd::Ones(k), rng);
      // The same singular vectors for every sigma_min: A = U diag(sigma) V'.
      Eigen::BDCSVD<Eigen::MatrixXd> uv(basis, Eigen::ComputeThinU | Eigen::ComputeThinV);
      auto matrix = [&](double smallest) {
        sigma[k - 1] = smallest;
        return Eigen::MatrixXd(uv.matrixU() * sigma.asDiagonal() * uv.matrixV().transpose());
      };
      double rejected = 0.1 * exact_limit, accepted = 100.0 * exact_limit;
      pinv.compute(matrix(rejected), 1e-12);
      ASSERT_TRUE(pinv.lastUsedSvd());
      pinv.compute(matrix(accepted), 1e-12);
      ASSERT_FALSE(pinv.lastUsedSvd());
      for (int step = 0; step < 60; ++step) {
        const double mid = std::sqrt(rejected * accepted);
        pinv.compute(matrix(mid), 1e-12);
        (pinv.lastUsedSvd() ? rejected : accepted) = mid;
      }
      const Eigen::MatrixXd A = matrix(accepted);
      pinv.compute(A, 1e-12);
      ASSERT_FALSE(pinv.lastUsedSvd());
      EXPECT_TRUE(exactTestAccepts(A, 1e-12)) << rows << "x" << cols << " accepted sigma_min " << accepted;
      EXPECT_LT(accepted, std::pow(k, 0.75) * 1.01 * exact_limit) << rows << "x" << cols << ": needlessly strict";
      // Stated bound at the boundary: 1e-6 relative (eps cond(G) = 2.2e-7 at
      // cond(G) = 1e9, with room for the constant).
      int rank = 0;
      const Eigen::MatrixXd expected = referencePinv(A, 1e-12, &rank);
      EXPECT_LT((pinv.result() - expected).norm(), 1e-6 * expected.norm()) << rows << "x" << cols;
    }
  }
}

// The same for the threshold condition, sigma_min > 10 t: bisection on t.
TEST(PseudoInverse, TheThresholdBoundaryIsSafe) {
  std::mt19937 rng(9);
  for (const auto& [rows, cols] : {std::pair{3, 12}, std::pair{6, 12}}) {
    const int k = std::min(rows, cols);
    PseudoInverse pinv(rows, cols);
    const Eigen::VectorXd sigma = Eigen::VectorXd::LinSpaced(k, 2.0, 0.01);
    const Eigen::MatrixXd A = withSingularValues(rows, cols, sigma, rng);
    double accepted = 1e-6, rejected = 1e-2;  // thresholds
    pinv.compute(A, accepted);
    ASSERT_FALSE(pinv.lastUsedSvd());
    pinv.compute(A, rejected);
    ASSERT_TRUE(pinv.lastUsedSvd());
    for (int step = 0; step < 60; ++step) {
      const double mid = std::sqrt(rejected * accepted);
      pinv.compute(A, mid);
      (pinv.lastUsedSvd() ? rejected : accepted) = mid;
    }
    pinv.compute(A, accepted);
    ASSERT_FALSE(pinv.lastUsedSvd());
    EXPECT_TRUE(exactTestAccepts(A, accepted)) << rows << "x" << cols << " threshold " << accepted;
    // The bound on lambda_min is within sqrt(k) of it: on sigma_min, k^0.25.
    EXPECT_GT(accepted, 0.1 * sigma[k - 1] / (std::pow(k, 0.25) * 1.01)) << "needlessly strict";
    int rank = 0;
    const Eigen::MatrixXd expected = referencePinv(A, accepted, &rank);
    EXPECT_EQ(rank, k);
    EXPECT_LT((pinv.result() - expected).norm(), 1e-12 * expected.norm());
  }
}

// Never accept what the exact test refuses: random matrices spread across
// the boundary, their smallest singular value log-uniform over four decades
// around it, some with two small singular values (where the bounds are
// loosest).
TEST(PseudoInverse, TheGramPathNeverAcceptsWhatTheExactTestRefuses) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> exponent(-6.5, -2.5);
  for (const auto& [rows, cols] : {std::pair{3, 12}, std::pair{6, 12}, std::pair{12, 3}}) {
    const int k = std::min(rows, cols);
    PseudoInverse pinv(rows, cols);
    int accepted = 0, refused = 0;
    for (int trial = 0; trial < 400; ++trial) {
      Eigen::VectorXd sigma = Eigen::VectorXd::LinSpaced(k, 1.0, 0.3);
      sigma[k - 1] = std::pow(10.0, exponent(rng));
      if (trial % 2 == 1) sigma[k - 2] = 1.5 * sigma[k - 1];
      std::sort(sigma.data(), sigma.data() + k, std::greater<>());
      const Eigen::MatrixXd A = withSingularValues(rows, cols, sigma, rng);
      const double threshold = trial % 3 == 0 ? 1e-5 : 1e-9;
      pinv.compute(A, threshold);
      if (pinv.lastUsedSvd()) {
        ++refused;
        continue;
      }
      ++accepted;
      EXPECT_TRUE(exactTestAccepts(A, threshold)) << rows << "x" << cols << " sigma " << sigma.transpose();
    }
    EXPECT_GT(accepted, 50);
    EXPECT_GT(refused, 50);
  }
}

// Near rank-deficient: the SVD decides and the threshold is honoured, a
// singular value just above it kept, one just below dropped.
TEST(PseudoInverse, NearRankDeficientTakesTheSvdAndHonoursTheThreshold) {
  std::mt19937 rng(17);
  for (const auto& [rows, cols] : {std::pair{3, 12}, std::pair{6, 12}, std::pair{12, 3}}) {
    const int k = std::min(rows, cols);
    PseudoInverse pinv(rows, cols);
    for (const double factor : {1.05, 0.95, 1e-3, 0.0}) {
      const double threshold = 1e-5;
      Eigen::VectorXd sigma = Eigen::VectorXd::LinSpaced(k, 2.0, 0.5);
      sigma[k - 1] = factor * threshold;
      const Eigen::MatrixXd A = withSingularValues(rows, cols, sigma, rng);
      const int rank = pinv.compute(A, threshold);
      EXPECT_TRUE(pinv.lastUsedSvd()) << factor;
      EXPECT_EQ(rank, factor > 1.0 ? k : k - 1) << factor;
      int expected_rank = 0;
      const Eigen::MatrixXd expected = referencePinv(A, threshold, &expected_rank);
      EXPECT_EQ(rank, expected_rank);
      // Kept, 1/sigma_min ~ 1e5 dominates the norm; dropped, the rest is O(1).
      EXPECT_LT((pinv.result() - expected).norm(), 1e-9 * expected.norm()) << factor;
      EXPECT_LT(std::abs(pinv.singularValues()[k - 1] - sigma[k - 1]), 1e-12) << factor;
    }
  }
}

TEST(PseudoInverse, ANonFiniteMatrixTakesTheSvd) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    for (const auto& [rows, cols] : {std::pair{3, 6}, std::pair{3, 12}, std::pair{12, 3}}) {
      PseudoInverse pinv(rows, cols);
      for (Eigen::Index at : {Eigen::Index{0}, Eigen::Index{4}, Eigen::Index{rows * cols - 1}}) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Identity(rows, cols);
        A.data()[at] = bad;
        pinv.compute(A, 1e-7);
        EXPECT_TRUE(pinv.lastUsedSvd()) << bad << " at " << at << " of " << rows << "x" << cols;
      }
    }
  }
}

// singularValues() is filled on demand: right after a Gram-path compute and
// after an SVD-path one, and a later compute() invalidates it. Before the
// first compute() there are none: it throws.
TEST(PseudoInverse, SingularValuesFollowTheLastCompute) {
  std::mt19937 rng(2);
  PseudoInverse pinv(3, 12);
  EXPECT_THROW(pinv.singularValues(), std::logic_error);
  EXPECT_THROW(pinv.compute(Eigen::MatrixXd::Identity(3, 3), 1e-7), std::invalid_argument);
  EXPECT_THROW(pinv.singularValues(), std::logic_error) << "a refused compute() computes nothing";
  const Eigen::MatrixXd good = withSingularValues(3, 12, Eigen::Vector3d(2.0, 1.0, 0.5), rng);
  const Eigen::MatrixXd singular = withSingularValues(3, 12, Eigen::Vector3d(3.0, 1.5, 0.0), rng);
  pinv.compute(good, 1e-7);
  ASSERT_FALSE(pinv.lastUsedSvd());
  EXPECT_LT((pinv.singularValues() - Eigen::Vector3d(2.0, 1.0, 0.5)).norm(), 1e-12);
  pinv.compute(singular, 1e-7);
  ASSERT_TRUE(pinv.lastUsedSvd());
  EXPECT_LT((pinv.singularValues() - Eigen::Vector3d(3.0, 1.5, 0.0)).norm(), 1e-12);
  pinv.compute(good, 1e-7);
  EXPECT_LT((pinv.singularValues() - Eigen::Vector3d(2.0, 1.0, 0.5)).norm(), 1e-12);
  pinv.computeBySvdOnly(good, 1e-7);
  EXPECT_TRUE(pinv.lastUsedSvd());
  EXPECT_LT((pinv.singularValues() - Eigen::Vector3d(2.0, 1.0, 0.5)).norm(), 1e-12);
  PseudoInverse svd_first(3, 12);
  svd_first.computeBySvdOnly(good, 1e-7);
  EXPECT_LT((svd_first.singularValues() - Eigen::Vector3d(2.0, 1.0, 0.5)).norm(), 1e-12);
}

}  // namespace
}  // namespace pab::control
