#pragma once
// Discrete Lyapunov equation  A' P A - P = -Q  for 2x2 matrices.

#include <Eigen/Core>

namespace pab::planner {

// Solves A' P A - P = -Q by vectorisation: vec(A' P A) = (A' kron A') vec(P), so
// (A' kron A' - I) vec(P) = -vec(Q), a 4x4 linear system (full-pivot LU).
// Unique when no product of two eigenvalues of A equals 1; P is symmetric
// positive definite for symmetric positive definite Q exactly when A is Schur
// stable (spectral radius < 1).
Eigen::Matrix2d solveDiscreteLyapunov(const Eigen::Matrix2d& A, const Eigen::Matrix2d& Q);

}  // namespace pab::planner
