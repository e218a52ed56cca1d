#include "control/wbdc_contact_cone.hpp"

namespace pab::control {

void contact_cone(ContactType type, const Eigen::Matrix3d& R, const WbdcParams& params, double mu,
                  double max_normal_force, Eigen::Ref<Eigen::MatrixXd> U,
                  Eigen::Ref<Eigen::VectorXd> u) {
  const int nvar = contact_variables(type);
  // Rows in the contact frame (local force f, local moment m); the world
  // reaction maps to them by R' on each 3-vector.
  Eigen::Matrix<double, kSurfaceContactRows, 6> local;
  local.setZero();
  // Friction pyramid: fz >= 0, mu fz -+ fx >= 0, mu fz -+ fy >= 0.
  local(0, 2) = 1.0;
  local(1, 0) = 1.0, local(1, 2) = mu;
  local(2, 0) = -1.0, local(2, 2) = mu;
  local(3, 1) = 1.0, local(3, 2) = mu;
  local(4, 1) = -1.0, local(4, 2) = mu;
  int row = 5;
  if (type == ContactType::kSurface) {
    // Contact wrench cone of a rectangular sole (Caron, Pham, Nakamura,
    // "Stability of surface contacts for humanoid robots", ICRA 2015):
    // centre of pressure inside the sole and the yaw-moment bounds.
    const double X = params.sole_half_length, Y = params.sole_half_width;
    // |mx| <= Y fz, |my| <= X fz.
    local(row, 3) = 1.0, local(row, 2) = Y, ++row;
    local(row, 3) = -1.0, local(row, 2) = Y, ++row;
    local(row, 4) = 1.0, local(row, 2) = X, ++row;
    local(row, 4) = -1.0, local(row, 2) = X, ++row;
    // Yaw moment (Caron et al., Eq. 16-17): for signs a, b,
    //   mz <= mu (X + Y) fz - a (Y fx + mu mx) - b (X fy + mu my),
    //   mz >= -mu (X + Y) fz + a (Y fx - mu mx) + b (X fy - mu my).
    for (const double sz : {-1.0, 1.0}) {  // -1: upper bound on mz, +1: lower
      for (const double a : {-1.0, 1.0}) {
        for (const double b : {-1.0, 1.0}) {
          local(row, 0) = -a * Y;
          local(row, 1) = -b * X;
          local(row, 2) = mu * (X + Y);
          local(row, 3) = a * mu * sz;
          local(row, 4) = b * mu * sz;
          local(row, 5) = sz;
          ++row;
        }
      }
    }
  }
  // Upper bound: -fz >= -max_normal_force.
  local(row, 2) = -1.0;
  const int rows = row + 1;
  u.head(rows).setZero();
  u[rows - 1] = -max_normal_force;
  // U = local * blockdiag(R', R').
  for (int block = 0; block < nvar / 3; ++block) {
    U.block(0, 3 * block, rows, 3).noalias() =
        local.block(0, 3 * block, rows, 3) * R.transpose();
  }
}

}  // namespace pab::control
