#include "control/pseudo_inverse.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/cholesky.hpp"

namespace pab::control {

namespace {
// The Gram path is taken when the smallest singular value is at least this
// many times the threshold (so rounding cannot move it across), and the
// Gram's condition number below 1 / kGramConditionFloor (so its rounding,
// eps times that condition number, stays below 2.2e-7 relative: A's own
// condition number below about 3e4).
constexpr double kThresholdMargin = 10.0;
constexpr double kGramConditionFloor = 1e-9;
// A backward-error argument, so that rounding cannot make the test accept a
// matrix that the exact test would refuse. The computed inverse X is about
// (G + E)^-1 with ||E|| <~ k^2 eps ||G|| (Cholesky and the triangular
// inversion are backward stable): 144 eps ~ 3.2e-14 ||G|| for k <= kMaxGram
// = 12. Forming G from A in floating point adds at most about n k eps ||G||
// (n = max(rows, cols)), 144 eps again for the 12-column shapes used here;
// the two give ||E|| <~ 6.4e-14 ||G||. By Weyl, lambda_min(G) >=
// lambda_min(G + E) - ||E|| = 1/||X|| - ||E||. The test accepts only if
// 1/||X|| >= lambda_min_bound > kGramConditionFloor * lambda_max_bound >=
// 1e-9 ||G||, so there ||E|| <~ 6.4e-14 * 1e9 = 6.4e-5 of 1/||X||, and
// lambda_min(G) >= (1 - 6.4e-5) / ||X||. Dividing the bound on ||X|| by
// (1 + kRoundingSlack) instead covers that 15 times over (and the O(k eps)
// rounding of the norms and the trace). The argument uses only the accepted
// set's bound on the computed X, never cond(G) itself. It holds while
// (k^2 + n k) eps * 1e9 stays below 1e-3: n up to about 360 at k = 12 (1500
// at k = 3); a longer matrix would need a larger slack.
constexpr double kRoundingSlack = 1e-3;

// The stance IK's shapes, 3 x 12 and 6 x 12, at compile-time sizes: Eigen
// unrolls and vectorises the two products (about a quarter of the Gram
// path's time at run-time sizes).
template <int K, int N, class Gram>
void gramWide(const Eigen::Ref<const Eigen::MatrixXd>& A, Gram& G) {
  const Eigen::Map<const Eigen::Matrix<double, K, N>, 0, Eigen::OuterStride<>> a(A.data(), K, N,
                                                                                 Eigen::OuterStride<>(A.outerStride()));
  const Eigen::Matrix<double, K, K> g = a.lazyProduct(a.transpose());
  G = g;
}

template <int K, int N, class Gram>
void pinvWide(const Eigen::Ref<const Eigen::MatrixXd>& A, const Gram& G, Eigen::MatrixXd& P) {
  const Eigen::Map<const Eigen::Matrix<double, K, N>, 0, Eigen::OuterStride<>> a(A.data(), K, N,
                                                                                 Eigen::OuterStride<>(A.outerStride()));
  const Eigen::Matrix<double, K, K> g = G;
  Eigen::Map<Eigen::Matrix<double, N, K>> p(P.data());
  p.noalias() = a.transpose().lazyProduct(g);
}

// G^-1 through G = L L' (M = L^-1), for K x K (K > 0) or k x k (K = 0).
template <int K, class Gram>
bool choleskyInverse(const Gram& G, Gram& L, Gram& M, Gram& inverse, Eigen::Index k) {
  const Eigen::Index n = K > 0 ? K : k;
  // G = L L'; a pivot that is not positive (or NaN) stops it: G is then not
  // numerically positive definite.
  if (!choleskyLower(G, L, n, [](Eigen::Index, double d) { return d > 0.0; })) return false;
  // M = L^-1, lower triangular, column by column (forward substitution).
  for (Eigen::Index j = 0; j < n; ++j) {
    M(j, j) = 1.0 / L(j, j);
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = 0.0;
      for (Eigen::Index p = j; p < i; ++p) s -= L(i, p) * M(p, j);
      M(i, j) = s / L(i, i);
    }
  }
  // G^-1 = M' M: entry (i, j) sums over p >= max(i, j), M being lower.
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j; i < n; ++i) {
      double s = 0.0;
      for (Eigen::Index p = i; p < n; ++p) s += M(p, i) * M(p, j);
      inverse(i, j) = s;
      inverse(j, i) = s;
    }
  }
  return true;
}
}  // namespace

PseudoInverse::PseudoInverse(int rows, int cols)
    : rows_(rows),
      cols_(cols),
      wide_(rows <= cols),
      matrix_(rows, cols),
      gram_(std::min({rows, cols, kMaxGram}), std::min({rows, cols, kMaxGram})),
      chol_(gram_.rows(), gram_.cols()),
      chol_inverse_(gram_.rows(), gram_.cols()),
      gram_inverse_(gram_.rows(), gram_.cols()),
      svd_(rows, cols, Eigen::ComputeThinU | Eigen::ComputeThinV),
      scaled_u_t_(std::min(rows, cols), rows),
      pinv_(cols, rows),
      gram_eigen_(gram_.rows()),
      singular_values_(std::min(rows, cols)) {
  if (rows < 1 || cols < 1) throw std::invalid_argument("PseudoInverse: empty matrix");
}

int PseudoInverse::compute(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold) {
  if (A.rows() != rows_ || A.cols() != cols_)  // the buffers, the Gram's fixed storage among them, are this size
    throw std::invalid_argument("PseudoInverse: a " + std::to_string(A.rows()) + " x " + std::to_string(A.cols()) +
                                " matrix given to one sized " + std::to_string(rows_) + " x " + std::to_string(cols_));
  singular_values_valid_ = false;
  computed_ = true;
  last_used_svd_ = !tryGram(A, threshold);
  return last_used_svd_ ? computeBySvd(A, threshold) : static_cast<int>(gram_.rows());
}

const Eigen::VectorXd& PseudoInverse::singularValues() {
  if (!computed_) throw std::logic_error("PseudoInverse::singularValues() before the first compute()");
  if (singular_values_valid_) return singular_values_;
  if (last_used_svd_) {
    singular_values_ = svd_.singularValues();
  } else {
    gram_eigen_.compute(gram_, Eigen::EigenvaluesOnly);  // ascending
    const auto& lambda = gram_eigen_.eigenvalues();
    const Eigen::Index k = lambda.size();
    for (Eigen::Index i = 0; i < k; ++i) singular_values_[i] = std::sqrt(std::max(0.0, lambda[k - 1 - i]));
  }
  singular_values_valid_ = true;
  return singular_values_;
}

bool PseudoInverse::tryGram(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold) {
  const Eigen::Index k = gram_.rows();
  if (std::min(rows_, cols_) > kMaxGram) return false;
  // lazyProduct: coefficient-wise evaluation, no GEMM blocking workspace on the heap.
  // G is computed in full (both triangles, symmetric to rounding).
  if (wide_ && cols_ == 12 && k == 6)
    gramWide<6, 12>(A, gram_);
  else if (wide_ && cols_ == 12 && k == 3)
    gramWide<3, 12>(A, gram_);
  else if (wide_)
    gram_.noalias() = A.lazyProduct(A.transpose());
  else
    gram_.noalias() = A.transpose().lazyProduct(A);

  // lambda_max <= min(trace(G), ||G||_1): G is symmetric positive
  // semi-definite, so its eigenvalues are >= 0 and sum to the trace; and any
  // induced norm bounds the spectral radius. A non-finite trace (a NaN or
  // infinite entry of A lands on G's diagonal) refuses the matrix here.
  const double trace = gram_.trace();
  if (!std::isfinite(trace)) return false;
  const double lambda_max_bound = std::min(trace, gram_.cwiseAbs().colwise().sum().maxCoeff());

  // Compile-time sizes for the stance IK's 3 x 3 and 6 x 6 Gram matrices let
  // the compiler unroll the loops.
  const bool positive = k == 6   ? choleskyInverse<6>(gram_, chol_, chol_inverse_, gram_inverse_, k)
                        : k == 3 ? choleskyInverse<3>(gram_, chol_, chol_inverse_, gram_inverse_, k)
                                 : choleskyInverse<0>(gram_, chol_, chol_inverse_, gram_inverse_, k);
  if (!positive) return false;

  // lambda_min = 1 / ||G^-1||_2 >= 1 / min(||G^-1||_F, ||G^-1||_1): the
  // Frobenius norm and any induced norm bound the spectral norm from above.
  // Each is within sqrt(k) of it, so the test below is at most k^1.5 stricter
  // on cond(G) than the exact one (k^0.75 on cond(A)); matrices in that band
  // take the SVD. The rounding slack keeps the bound on the safe side.
  const double frobenius = gram_inverse_.norm();
  if (!std::isfinite(frobenius)) return false;
  const double inverse_norm_bound =
      (1.0 + kRoundingSlack) * std::min(frobenius, gram_inverse_.cwiseAbs().colwise().sum().maxCoeff());
  const double lambda_min_bound = 1.0 / inverse_norm_bound;
  // The same two conditions as on the exact eigenvalues, on bounds that can
  // only make them harder to meet.
  if (!(lambda_min_bound > kGramConditionFloor * lambda_max_bound)) return false;
  const double margin = kThresholdMargin * threshold;
  if (!(lambda_min_bound > margin * margin)) return false;

  if (wide_ && cols_ == 12 && k == 6)
    pinvWide<6, 12>(A, gram_inverse_, pinv_);
  else if (wide_ && cols_ == 12 && k == 3)
    pinvWide<3, 12>(A, gram_inverse_, pinv_);
  else if (wide_)
    pinv_.noalias() = A.transpose().lazyProduct(gram_inverse_);  // A' (A A')^-1
  else
    pinv_.noalias() = gram_inverse_.lazyProduct(A.transpose());  // (A' A)^-1 A'
  return true;
}

int PseudoInverse::computeBySvd(const Eigen::Ref<const Eigen::MatrixXd>& A, double threshold) {
  // JacobiSVD::compute allocates when given an Eigen::Ref; from a plain
  // matrix of the preallocated size it does not.
  singular_values_valid_ = false;
  computed_ = true;
  matrix_ = A;
  svd_.compute(matrix_);
  const Eigen::VectorXd& sigma = svd_.singularValues();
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
