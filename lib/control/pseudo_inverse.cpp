#include "control/pseudo_inverse.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pab::control {

namespace {
// The Gram path is taken when the smallest singular value is at least this
// many times the threshold (so rounding cannot move it across), and the
// Gram's condition number below 1 / kGramConditionFloor (so its rounding,
// eps times that condition number, stays below 2.2e-7 relative: A's own
// condition number below about 3e4).
constexpr double kThresholdMargin = 10.0;
constexpr double kGramConditionFloor = 1e-9;
}  // namespace

PseudoInverse::PseudoInverse(int rows, int cols)
    : rows_(rows),
      cols_(cols),
      wide_(rows <= cols),
      matrix_(rows, cols),
      gram_(std::min({rows, cols, kMaxGram}), std::min({rows, cols, kMaxGram})),
      gram_eigen_(std::min({rows, cols, kMaxGram})),
      gram_scaled_u_t_(gram_.rows(), gram_.cols()),
      gram_inverse_(gram_.rows(), gram_.cols()),
      svd_(rows, cols, Eigen::ComputeThinU | Eigen::ComputeThinV),
      scaled_u_t_(std::min(rows, cols), rows),
      singular_values_(std::min(rows, cols)),
      pinv_(cols, rows) {
  if (rows < 1 || cols < 1) throw std::invalid_argument("PseudoInverse: empty matrix");
}

int PseudoInverse::compute(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold) {
  if (A.rows() != rows_ || A.cols() != cols_)  // the buffers, the Gram's fixed storage among them, are this size
    throw std::invalid_argument("PseudoInverse: a " + std::to_string(A.rows()) + " x " + std::to_string(A.cols()) +
                                " matrix given to one sized " + std::to_string(rows_) + " x " + std::to_string(cols_));
  last_used_svd_ = !tryGram(A, threshold);
  return last_used_svd_ ? computeBySvd(A, threshold) : static_cast<int>(singular_values_.size());
}

bool PseudoInverse::tryGram(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold) {
  if (std::min(rows_, cols_) > kMaxGram) return false;
  // lazyProduct: coefficient-wise evaluation, no GEMM blocking workspace on the heap.
  if (wide_)
    gram_.noalias() = A.lazyProduct(A.transpose());
  else
    gram_.noalias() = A.transpose().lazyProduct(A);
  gram_eigen_.compute(gram_);  // eigenvalues ascending
  if (gram_eigen_.info() != Eigen::Success) return false;
  const auto& lambda = gram_eigen_.eigenvalues();
  const Eigen::Index k = lambda.size();
  const double lambda_min = lambda[0], lambda_max = lambda[k - 1];
  if (!(lambda_min > kGramConditionFloor * lambda_max)) return false;  // also catches NaN
  const double margin = kThresholdMargin * threshold;
  if (!(lambda_min > margin * margin)) return false;

  const GramMatrix& U = gram_eigen_.eigenvectors();
  for (Eigen::Index i = 0; i < k; ++i) {
    singular_values_[i] = std::sqrt(lambda[k - 1 - i]);
    gram_scaled_u_t_.row(i) = U.col(i).transpose() / lambda[i];
  }
  gram_inverse_.noalias() = U.lazyProduct(gram_scaled_u_t_);
  if (wide_)
    pinv_.noalias() = A.transpose().lazyProduct(gram_inverse_);  // A' (A A')^-1
  else
    pinv_.noalias() = gram_inverse_.lazyProduct(A.transpose());  // (A' A)^-1 A'
  return true;
}

int PseudoInverse::computeBySvd(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold) {
  // JacobiSVD::compute allocates when given an Eigen::Ref; from a plain
  // matrix of the preallocated size it does not.
  matrix_ = A;
  svd_.compute(matrix_);
  const Eigen::VectorXd& sigma = svd_.singularValues();
  singular_values_ = sigma;
  int rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    const double inverse = sigma[i] > threshold ? 1.0 / sigma[i] : 0.0;
    rank += inverse > 0.0 ? 1 : 0;
    scaled_u_t_.row(i) = inverse * svd_.matrixU().col(i).transpose();
  }
  pinv_.noalias() = svd_.matrixV().lazyProduct(scaled_u_t_);
  return rank;
}

}  // namespace pab::control
