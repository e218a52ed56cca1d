// PseudoInverse against an independent reference: the pseudo-inverse from
// Eigen's BDCSVD (a different SVD algorithm from the JacobiSVD fallback),
// truncated at the same threshold, and the Moore-Penrose conditions. Covers
// the Gram path (well conditioned), the SVD fallback (rank-deficient, a
// singular value near the threshold) and wide, square and tall shapes.

#include "control/pseudo_inverse.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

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

TEST(PseudoInverse, ANonFiniteMatrixTakesTheSvd) {
  PseudoInverse pinv(3, 6);
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 6);
  A(1, 1) = std::numeric_limits<double>::quiet_NaN();
  pinv.compute(A, 1e-7);
  EXPECT_TRUE(pinv.lastUsedSvd());
}

}  // namespace
}  // namespace pab::control
