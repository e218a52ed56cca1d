#pragma once
// QPs with the shape and scale of Mercury's WBDC (paper Eq. 9): variables
// [F (3 per point foot), rho (12)], cost 2 diag(W, R) with W = (1, 1, 0.001)
// per foot and R = 100 (facts file), the six floating-base rows as
// equalities, per foot a 5-row friction pyramid (mu 0.3) plus Fz <= bound.
// The floating-base rows are those of a 20 kg robot with feet 0.89 m below
// and 0.14 m beside the base; the rho block is a fixed, well-conditioned
// stand-in for S_f A N_c. Recorded problems from the real controller are in
// tests/bench/control/.

#include <cmath>

#include <Eigen/Core>

namespace pab::qp::bench {

struct DenseQp {
  Eigen::MatrixXd G, CE, CI;
  Eigen::VectorXd g, ce, ci;
};

// last_foot_bound: normal-force bound of the last foot (N); 10 N mid-transition.
inline DenseQp wbdc_shaped_problem(int contacts, double last_foot_bound = 200.0) {
  const int nv = 12, nf = 3 * contacts, n = nf + nv;
  const double mass = 20.28, gravity = 9.81, mu = 0.3, fz_max = 200.0;
  DenseQp qp;
  qp.G = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < contacts; ++c) {
    qp.G(3 * c, 3 * c) = 2.0;
    qp.G(3 * c + 1, 3 * c + 1) = 2.0;
    qp.G(3 * c + 2, 3 * c + 2) = 0.002;
  }
  qp.G.bottomRightCorner(nv, nv).diagonal().setConstant(200.0);
  qp.g = Eigen::VectorXd::Zero(n);

  // S_f (A qdd + b + g - Jc' F) = 0 with qdd = qdd0 + N rho:
  // -S_f Jc' F + S_f A N rho = -S_f (A qdd0 + b + g).
  qp.CE = Eigen::MatrixXd::Zero(6, n);
  for (int c = 0; c < contacts; ++c) {
    const Eigen::Vector3d p(0.01, c == 0 ? -0.14 : 0.14, -0.89);  // foot from base
    Eigen::Matrix3d skew;
    skew << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    qp.CE.block(0, 3 * c, 3, 3) = -Eigen::Matrix3d::Identity();
    qp.CE.block(3, 3 * c, 3, 3) = -skew;
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < nv; ++j) {
      qp.CE(i, nf + j) = (i == j ? mass : 0.0) + 0.3 * std::sin(1.0 + i * 7.0 + j * 3.0);
    }
  }
  qp.ce = Eigen::VectorXd::Zero(6);
  qp.ce(2) = -mass * gravity;
  qp.ce(3) = 0.4;  // a small gravity moment about the base (CoM ahead of the feet)

  qp.CI = Eigen::MatrixXd::Zero(6 * contacts, n);
  qp.ci = Eigen::VectorXd::Zero(6 * contacts);
  for (int c = 0; c < contacts; ++c) {
    const int r = 6 * c, x = 3 * c, y = 3 * c + 1, z = 3 * c + 2;
    qp.CI(r, z) = 1.0;                                  // Fz >= 0
    qp.CI(r + 1, x) = 1.0, qp.CI(r + 1, z) = mu;        // mu Fz + Fx >= 0
    qp.CI(r + 2, x) = -1.0, qp.CI(r + 2, z) = mu;       // mu Fz - Fx >= 0
    qp.CI(r + 3, y) = 1.0, qp.CI(r + 3, z) = mu;
    qp.CI(r + 4, y) = -1.0, qp.CI(r + 4, z) = mu;
    qp.CI(r + 5, z) = -1.0;                             // Fz <= bound
    qp.ci(r + 5) = -(c + 1 == contacts ? last_foot_bound : fz_max);
  }
  return qp;
}

}  // namespace pab::qp::bench
