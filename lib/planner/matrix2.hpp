#pragma once
// Closed-form spectra of 2x2 matrices. The analysis only ever needs 2x2, and
// the closed forms are exact, allocation free and avoid Eigen's iterative
// solvers (whose GCC 12 -Wmaybe-uninitialized false positives would break the
// warning-clean build).

#include <Eigen/Core>
#include <Eigen/LU>  // determinant()
#include <algorithm>
#include <cmath>
#include <complex>

namespace pab::planner {

// Eigenvalues of a general 2x2 matrix, roots of l^2 - tr l + det = 0; the
// first has the larger real part (or is the one with positive imaginary part).
inline Eigen::Vector2cd eigenvalues2(const Eigen::Matrix2d& M) {
  const double half_tr = 0.5 * M.trace();
  const std::complex<double> root = std::sqrt(std::complex<double>(half_tr * half_tr - M.determinant()));
  return {half_tr + root, half_tr - root};
}

// Eigenvalues of a symmetric 2x2 matrix, ascending.
inline Eigen::Vector2d symmetricEigenvalues2(const Eigen::Matrix2d& S) {
  const double mean = 0.5 * (S(0, 0) + S(1, 1));
  const double radius = std::hypot(0.5 * (S(0, 0) - S(1, 1)), 0.5 * (S(0, 1) + S(1, 0)));
  return {mean - radius, mean + radius};
}

// Largest singular value (induced 2-norm) of a matrix with at most two
// columns; the Euclidean norm for one column.
template <typename Derived>
double spectralNorm(const Eigen::MatrixBase<Derived>& M) {
  static_assert(Derived::ColsAtCompileTime == 1 || Derived::ColsAtCompileTime == 2,
                "spectralNorm is closed form for one or two columns");
  if constexpr (Derived::ColsAtCompileTime == 1) {
    return M.norm();
  } else {
    const Eigen::Matrix2d gram = M.transpose() * M;
    return std::sqrt(std::max(symmetricEigenvalues2(gram)(1), 0.0));
  }
}

}  // namespace pab::planner
