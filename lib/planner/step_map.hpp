#pragma once
// The planner as a discrete system from one foot switch to the next, for one
// axis (paper Eq. 12-18). State x = [position, velocity] of the CoM relative
// to the target, input p = landing location relative to the target.
//
//   x_{k+1} = A x_k + B p_k                    (Eq. 12-14)
//   p_k     = K x_k                            (Eq. 16)
//   x_{k+1} = A_c x_k,   A_c = A + B K         (Eq. 17-18)
//
// Sign of A_c: Eq. 14 defines B with the minus signs already inside
// (B = [1 - cosh, -w sinh]') and Eq. 16 adds p with a plus, so substituting
// Eq. 16 into Eq. 12 gives A + BK, as Eq. 17 says. Eq. 24 writes A - BK; that is
// a typo (it would need B with the opposite sign). The uncertainty analysis
// uses A + BK throughout; tests check it against the closed-form LIP.

#include <Eigen/Core>

namespace pab::planner {

struct StepMapParams {
  double omega = 0.0;        // [1/s] sqrt(g / h)
  double t_prime = 0.18;     // [s] velocity-reversal time, paper Table I
  double kappa = 0.09;       // [-] bias toward the origin, paper Table I (y axis)
  double step_period = 0.33; // [s] time between foot switches T (see uncertainty.hpp)
};

struct StepMap {
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();     // Eq. 13: free LIP flow over T around a foot at the origin
  Eigen::Vector2d B = Eigen::Vector2d::Zero();     // Eq. 14: effect of the foot location
  Eigen::RowVector2d K = Eigen::RowVector2d::Zero();  // Eq. 18: [1 + kappa, coth(w t') / w]
  Eigen::Matrix2d A_c = Eigen::Matrix2d::Zero();   // Eq. 17: one-step closed loop A + B K
  Eigen::Matrix2d A_cc = Eigen::Matrix2d::Zero();  // Eq. 25: two-step closed loop A_c^2
};

StepMap makeStepMap(const StepMapParams& params);

// One step of Eq. 19 with observation error delta and landing error eta:
//   x_{k+1} = A x_k + B (K (x_k + delta) + eta).
Eigen::Vector2d stepWithErrors(const StepMap& map, const Eigen::Vector2d& x,
                               const Eigen::Vector2d& delta, double eta);

}  // namespace pab::planner
