#include "planner/discrete_lyapunov.hpp"

#include <Eigen/LU>

namespace pab::planner {

Eigen::Matrix2d solveDiscreteLyapunov(const Eigen::Matrix2d& A, const Eigen::Matrix2d& Q) {
  // Column-major vec: vec(X)[i + 2 j] = X(i, j); (A' kron A')(i+2j, k+2l) = A(k,i) A(l,j).
  Eigen::Matrix4d M;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      for (int l = 0; l < 2; ++l)
        for (int k = 0; k < 2; ++k) M(i + 2 * j, k + 2 * l) = A(k, i) * A(l, j);
  M -= Eigen::Matrix4d::Identity();
  const Eigen::Vector4d vecQ = Eigen::Map<const Eigen::Vector4d>(Q.data());
  const Eigen::Vector4d vecP = M.fullPivLu().solve(-vecQ);
  Eigen::Matrix2d P = Eigen::Map<const Eigen::Matrix2d>(vecP.data());
  return 0.5 * (P + P.transpose());  // symmetric by construction; remove round-off
}

}  // namespace pab::planner
