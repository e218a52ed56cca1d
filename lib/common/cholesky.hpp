#pragma once
// The dense Cholesky factorisation G = L L' the solvers write out for their
// small matrices (n <= 18: no blocking, no pivoting, nothing on the heap),
// one loop for all of them; each caller decides which pivots it accepts.

#include <cmath>

#include <Eigen/Core>

namespace pab {

// Lower L of the leading n x n block of the symmetric G, column by column;
// only G's lower triangle is read and L may be G itself (in place; the upper
// triangle is left alone). accept_pivot(j, d) sees each pivot d (L_jj^2)
// before its square root; false at the first refused one, L then partial.
template <class In, class Out, class AcceptPivot>
bool choleskyLower(const In& G, Out& L, Eigen::Index n, AcceptPivot accept_pivot) {
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = G(j, j);
    for (Eigen::Index p = 0; p < j; ++p) d -= L(j, p) * L(j, p);
    if (!accept_pivot(j, d)) return false;
    const double ljj = std::sqrt(d);
    L(j, j) = ljj;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = G(i, j);
      for (Eigen::Index p = 0; p < j; ++p) s -= L(i, p) * L(j, p);
      L(i, j) = s / ljj;
    }
  }
  return true;
}

}  // namespace pab
