#include "control/pseudo_inverse.hpp"

#include <algorithm>
#include <stdexcept>

namespace pab::control {

PseudoInverse::PseudoInverse(int rows, int cols)
    : rows_(rows),
      cols_(cols),
      matrix_(rows, cols),
      svd_(rows, cols, Eigen::ComputeThinU | Eigen::ComputeThinV),
      scaled_u_t_(std::min(rows, cols), rows),
      pinv_(cols, rows) {
  if (rows < 1 || cols < 1) throw std::invalid_argument("PseudoInverse: empty matrix");
}

int PseudoInverse::compute(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold) {
  // JacobiSVD::compute allocates when given an Eigen::Ref; from a plain
  // matrix of the preallocated size it does not.
  matrix_ = A;
  svd_.compute(matrix_);
  const Eigen::VectorXd& sigma = svd_.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    const double inverse = sigma[i] > threshold ? 1.0 / sigma[i] : 0.0;
    rank += inverse > 0.0 ? 1 : 0;
    scaled_u_t_.row(i) = inverse * svd_.matrixU().col(i).transpose();
  }
  // lazyProduct: coefficient-wise evaluation, no GEMM blocking workspace on the heap.
  pinv_.noalias() = svd_.matrixV().lazyProduct(scaled_u_t_);
  return rank;
}

}  // namespace pab::control
