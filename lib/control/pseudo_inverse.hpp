#pragma once
// Truncated-SVD pseudo-inverse with every buffer sized at construction, so
// compute() does not allocate (Eigen's JacobiSVD reuses its storage when the
// matrix size is unchanged). Singular values at or below `threshold` are
// treated as zero: the facts file's 1e-5 (double support) and 1e-7 (single
// support) thresholds are absolute values on the singular values.

#include <Eigen/Core>
#include <Eigen/SVD>

namespace pab::control {

class PseudoInverse {
 public:
  PseudoInverse(int rows, int cols);

  int rows() const { return rows_; }
  int cols() const { return cols_; }

  // A^+ (cols x rows) of A (rows x cols). Returns the numerical rank.
  int compute(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold);
  const Eigen::MatrixXd& result() const { return pinv_; }
  const Eigen::VectorXd& singularValues() const { return svd_.singularValues(); }

 private:
  int rows_, cols_;
  Eigen::MatrixXd matrix_;      // copy of A, rows x cols
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::MatrixXd scaled_u_t_;  // diag(1/sigma) U^T, k x rows
  Eigen::MatrixXd pinv_;        // cols x rows
};

}  // namespace pab::control
