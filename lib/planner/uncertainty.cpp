#include "planner/uncertainty.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "planner/discrete_lyapunov.hpp"
#include "planner/matrix2.hpp"

namespace pab::planner {

void validate(const UncertaintyParams& params, const SourceLocation& where) {
  auto require = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(where, what);
  };
  require(params.gravity > 0.0, "gravity must be > 0 m/s^2");
  require(params.height > 0.0, "CoM height must be > 0 m");
  require(params.t_prime > 0.0, "t' must be > 0 s");
  require(std::isfinite(params.kappa), "kappa must be finite");
  require(params.step_period > 0.0, "step period must be > 0 s");
  require(params.step_limit > 0.0, "step limit must be > 0 m");
}

double FeasibleSet::inscribedRadius() const { return step_limit / step_row.norm(); }

bool FeasibleSet::contains(const Eigen::Vector2d& x) const {
  return std::abs(step_row.dot(x)) <= step_limit;
}

UncertaintyAnalysis analyzeUncertainty(const UncertaintyParams& params) {
  UncertaintyAnalysis out;
  out.params = params;
  const double omega = std::sqrt(params.gravity / params.height);
  out.map = makeStepMap({omega, params.t_prime, params.kappa, params.step_period});
  const StepMap& m = out.map;

  out.eigenvalues = eigenvalues2(m.A_c);
  out.spectral_radius = out.eigenvalues.cwiseAbs().maxCoeff();

  out.P = solveDiscreteLyapunov(m.A_cc, Eigen::Matrix2d::Identity());
  out.P_positive_definite = out.P.allFinite() && symmetricEigenvalues2(out.P)(0) > 0.0;

  // Eq. 27.
  const Eigen::Matrix2d decrease = m.A_cc.transpose() * out.P * m.A_cc - out.P;
  out.a = -symmetricEigenvalues2(decrease)(1);

  // The four terms of zeta (Eq. 26) as zeta_i = M_i e_i.
  const Eigen::Matrix2d M_delta = m.A_c * m.B * m.K;  // delta
  const Eigen::Matrix2d M_delta_next = m.B * m.K;     // delta'
  const Eigen::Vector2d M_eta = m.A_c * m.B;          // eta
  const Eigen::Vector2d M_eta_next = m.B;             // eta'

  // Eq. 28: |2 zeta' P A_cc x| <= 2 |x| sum_i |A_cc' P M_i| m_i.
  const Eigen::Matrix2d AtP = m.A_cc.transpose() * out.P;
  out.b_delta = spectralNorm(AtP * M_delta) + spectralNorm(AtP * M_delta_next);
  out.b_eta = spectralNorm(AtP * M_eta) + spectralNorm(AtP * M_eta_next);

  // Eq. 29: zeta' P zeta = sum_ij e_i' M_i' P M_j e_j <= sum_ij |M_i' P M_j| m_i m_j.
  const std::array<Eigen::Matrix2d, 2> Md{M_delta, M_delta_next};
  const std::array<Eigen::Vector2d, 2> Me{M_eta, M_eta_next};
  out.c_dd = out.c_de = out.c_ee = 0.0;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      out.c_dd += spectralNorm(Md[i].transpose() * out.P * Md[j]);
      out.c_de += 2.0 * spectralNorm(Md[i].transpose() * out.P * Me[j]);  // ij and ji terms
      out.c_ee += std::abs(Me[i].dot(out.P * Me[j]));
    }
  }

  out.feasible.step_row << params.kappa, m.K(1);
  out.feasible.step_limit = params.step_limit;
  // Every later step s A_c^j x of the error-free loop; the powers decay when
  // stable, so 500 steps cover any reasonable spectral radius to many digits.
  double recursive = out.feasible.inscribedRadius();
  if (out.spectral_radius < 1.0) {
    Eigen::RowVector2d row = out.feasible.step_row;
    for (int j = 1; j < 500; ++j) {
      row = row * m.A_c;
      recursive = std::min(recursive, params.step_limit / row.norm());
    }
  } else {
    recursive = 0.0;  // some direction grows without bound
  }
  out.feasible.recursive_inscribed_radius = recursive;
  // p_k - p_{k-1} = K x_k - K x_{k-1}, x_{k-1} = A_c^-1 x_k.
  if (std::abs(m.A_c.determinant()) > 1e-12) {
    out.feasible.foot_to_foot_row = m.K * (Eigen::Matrix2d::Identity() - m.A_c.inverse());
    out.feasible.foot_to_foot_inscribed_radius = params.step_limit / out.feasible.foot_to_foot_row.norm();
  }
  return out;
}

BallBounds ballBounds(const UncertaintyAnalysis& an, const ErrorBounds& e) {
  BallBounds ball;
  ball.a = an.a;
  ball.b = e.delta_max * an.b_delta + e.eta_max * an.b_eta;
  ball.c = an.c_dd * e.delta_max * e.delta_max + an.c_de * e.delta_max * e.eta_max +
           an.c_ee * e.eta_max * e.eta_max;
  ball.radius = ball.a > 0.0 ? (ball.b + std::sqrt(ball.b * ball.b + ball.a * ball.c)) / ball.a
                             : std::numeric_limits<double>::infinity();
  return ball;
}

bool ballInsideFeasibleSet(const UncertaintyAnalysis& analysis, const BallBounds& ball) {
  return ball.radius <= analysis.feasible.recursive_inscribed_radius;
}

double lyapunovDifferenceBound(const BallBounds& ball, double x_norm) {
  return -ball.a * x_norm * x_norm + 2.0 * ball.b * x_norm + ball.c;
}

double lyapunovDifference(const UncertaintyAnalysis& an, const Eigen::Vector2d& x,
                          const Eigen::Vector2d& delta, const Eigen::Vector2d& delta_next,
                          double eta, double eta_next) {
  const Eigen::Vector2d x1 = stepWithErrors(an.map, x, delta, eta);
  const Eigen::Vector2d x2 = stepWithErrors(an.map, x1, delta_next, eta_next);
  return x2.dot(an.P * x2) - x.dot(an.P * x);
}

}  // namespace pab::planner
