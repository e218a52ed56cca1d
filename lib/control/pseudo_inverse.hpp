#pragma once
// Truncated pseudo-inverse with every buffer sized at construction, so
// compute() does not allocate. Singular values at or below `threshold` are
// treated as zero: the facts file's 1e-5 (double support) and 1e-7 (single
// support) thresholds are absolute values on the singular values.
//
// Two paths, one result. A well-conditioned matrix (every singular value well
// above the threshold) is inverted through the eigen-decomposition of its
// smaller Gram matrix, A A' = U S^2 U' for a wide A: A^+ = A' U S^-2 U'. That
// is a third of the SVD path's time on the 3 x 12 and 6 x 12 contact
// Jacobians of every tick (tests/bench/control). Squaring A squares its
// condition number, so anything near rank-deficient, or with a singular value
// near the threshold, takes the SVD, which decides the rank.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace pab::control {

class PseudoInverse {
 public:
  PseudoInverse(int rows, int cols);

  int rows() const { return rows_; }
  int cols() const { return cols_; }

  // A^+ (cols x rows) of A (rows x cols). Returns the numerical rank. Throws
  // std::invalid_argument for an A of another size.
  int compute(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold);
  const Eigen::MatrixXd& result() const { return pinv_; }
  // Singular values of the last A, largest first.
  const Eigen::VectorXd& singularValues() const { return singular_values_; }
  // Whether the last compute() took the SVD (for tests).
  bool lastUsedSvd() const { return last_used_svd_; }
  // The SVD path whatever the matrix (for benchmarks: the reference).
  int computeBySvdOnly(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold) {
    return computeBySvd(A, threshold);
  }

 private:
  // Up to this size the Gram matrix and its eigen-decomposition are stored
  // inline, in the object (Eigen's dynamic SelfAdjointEigenSolver allocates a
  // workspace in compute()); larger matrices always take the SVD.
  static constexpr int kMaxGram = 12;
  using GramMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxGram, kMaxGram>;

  bool tryGram(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold);
  int computeBySvd(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold);

  int rows_, cols_;
  bool wide_;                   // rows <= cols: the Gram matrix is A A'
  Eigen::MatrixXd matrix_;      // copy of A, rows x cols
  GramMatrix gram_;             // k x k, k = min(rows, cols)
  Eigen::SelfAdjointEigenSolver<GramMatrix> gram_eigen_;
  GramMatrix gram_scaled_u_t_;  // diag(1/sigma^2) U', k x k
  GramMatrix gram_inverse_;     // (A A')^-1 or (A' A)^-1, k x k
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::MatrixXd scaled_u_t_;  // diag(1/sigma) U^T, k x rows
  Eigen::VectorXd singular_values_;
  Eigen::MatrixXd pinv_;        // cols x rows
  bool last_used_svd_ = false;
};

}  // namespace pab::control
