#pragma once
// Truncated pseudo-inverse with every buffer sized at construction, so
// compute() does not allocate. Singular values at or below `threshold` are
// treated as zero: the facts file's 1e-5 (double support) and 1e-7 (single
// support) thresholds are absolute values on the singular values.
//
// Two paths, one result. A well-conditioned matrix (every singular value well
// above the threshold) is inverted through a Cholesky factorisation of its
// smaller Gram matrix, G = A A' = L L' for a wide A: A^+ = A' G^-1, with
// G^-1 = L^-T L^-1. The acceptance test is not the exact eigenvalues of G
// but guaranteed bounds on them (see tryGram), so it only ever accepts a
// matrix that the exact test would. Squaring A squares its condition number,
// so anything near rank-deficient, with a singular value near the threshold,
// or in the narrow band where the bounds are too loose to decide, takes the
// SVD, which decides the rank.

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
  // Singular values of the last A, largest first. compute() does not pay for
  // them: on the Gram path they are the square roots of the Gram matrix's
  // eigenvalues, decomposed at the first call after compute() (not
  // allocation-free on every Eigen version). Not const: it fills a cache in
  // the object, so like compute() it needs exclusive access. Throws
  // std::logic_error before the first compute(). The reference is valid
  // until the next compute(). For tests and diagnostics.
  const Eigen::VectorXd& singularValues();
  // Whether the last compute() took the SVD (for tests).
  bool lastUsedSvd() const { return last_used_svd_; }
  // The SVD path whatever the matrix (for benchmarks: the reference).
  int computeBySvdOnly(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold) {
    last_used_svd_ = true;
    return computeBySvd(A, threshold);
  }

 private:
  // Up to this size the Gram matrix and its factors are stored inline, in the
  // object; larger matrices always take the SVD.
  static constexpr int kMaxGram = 12;
  using GramMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxGram, kMaxGram>;

  bool tryGram(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold);
  int computeBySvd(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold);

  int rows_, cols_;
  bool wide_;                   // rows <= cols: the Gram matrix is A A'
  Eigen::MatrixXd matrix_;      // copy of A, rows x cols
  GramMatrix gram_;             // k x k, k = min(rows, cols)
  GramMatrix chol_;             // L (lower triangle), G = L L'
  GramMatrix chol_inverse_;     // L^-1 (lower triangle)
  GramMatrix gram_inverse_;     // G^-1 = L^-T L^-1, k x k
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::MatrixXd scaled_u_t_;  // diag(1/sigma) U^T, k x rows
  Eigen::MatrixXd pinv_;        // cols x rows
  bool last_used_svd_ = false;
  bool computed_ = false;  // a compute() has filled the buffers
  // The on-demand singular values of the Gram path (singularValues()).
  Eigen::SelfAdjointEigenSolver<GramMatrix> gram_eigen_;
  Eigen::VectorXd singular_values_;
  bool singular_values_valid_ = false;
};

}  // namespace pab::control
