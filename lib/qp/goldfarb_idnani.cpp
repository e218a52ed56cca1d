#include "qp/goldfarb_idnani.hpp"

#include "common/cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pab::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A Cholesky pivot below this fraction of its own diagonal entry G_jj means
// column j is (to about 1e5 machine epsilons) a combination of the earlier
// ones: G is singular or indefinite to working precision. Relative to G_jj,
// so diagonal scaling (weights 1e-3 next to 1e8) does not trip it.
constexpr double kPivotTol = 1e-11;

// A constraint normal n is treated as linearly dependent on the active ones
// when its component outside their span in the G^-1 metric, |J2' n|, is
// below this fraction of |J' n|. Rounding in the rotated J is ~1e-15 |J' n|;
// the margin keeps near-dependent constraints from producing huge steps.
constexpr double kDependenceTol = 1e-10;

// A constraint is violated when n'x - b < -kFeasibilityTol (1 + |b| + |n| |x|):
// about 4500 machine epsilons relative to the magnitudes the residual is
// computed from, so the solver does not chase rounding noise.
constexpr double kFeasibilityTol = 1e-12;

// The answer is reported optimal only when its stationarity residual
// |G x + g - CE' lambda - CI' mu|_inf is at most this fraction of the largest
// term it is summed from (|G x|, |g|, |lambda_k| |n_k|, |mu_k| |n_k|, in
// inf-norms). The residual grows about as cond(G) x 1e-16 (measured on 500
// random problems of 10 variables per condition number: 6e-11 at 1e6, 6e-9
// at 1e8, 6e-7 at 1e10), so 1e-6 accepts every Hessian up to ~1e10 and
// refuses an answer whose forces balance to fewer than six digits.
constexpr double kStationarityTol = 1e-6;

// Plane rotation [c s; -s c] that maps (a, b) to (h, 0). With b = 0 it is
// the identity (h = a, of either sign), so structural zeros cost nothing.
struct Givens {
  double c = 1.0, s = 0.0, h = 0.0;
};

Givens make_givens(double a, double b) {
  if (b == 0.0) return {1.0, 0.0, a};
  const double h = std::sqrt(a * a + b * b);
  return {a / h, b / h, h};
}

// Columns i, k of M <- (c M_i + s M_k, -s M_i + c M_k), first n rows.
void rotate_columns(Eigen::MatrixXd& M, int n, int i, int k, const Givens& G) {
  double* a = M.col(i).data();
  double* b = M.col(k).data();
  for (int row = 0; row < n; ++row) {
    const double ai = a[row], bi = b[row];
    a[row] = G.c * ai + G.s * bi;
    b[row] = -G.s * ai + G.c * bi;
  }
}

// True when every entry below the diagonal is +0.0 (the only zeros for which
// the general Cholesky recursion yields exactly +0.0 in L).
bool lower_triangle_is_zero(const Eigen::Ref<const Eigen::MatrixXd>& G) {
  const Eigen::Index n = G.rows();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i)
      if (G(i, j) != 0.0 || std::signbit(G(i, j))) return false;
  return true;
}

}  // namespace

Solution::Solution(const Capacity& capacity)
    : x_(Eigen::VectorXd::Zero(capacity.variables)),
      lambda_(Eigen::VectorXd::Zero(capacity.equalities)),
      mu_(Eigen::VectorXd::Zero(capacity.inequalities)),
      active_inequalities_(static_cast<std::size_t>(capacity.inequalities), 0) {}

GoldfarbIdnaniSolver::GoldfarbIdnaniSolver(const Capacity& capacity)
    : capacity_(capacity),
      max_iterations_(50 + 10 * (capacity.equalities + capacity.inequalities)),
      L_(Eigen::MatrixXd::Zero(capacity.variables, capacity.variables)),
      J_(Eigen::MatrixXd::Zero(capacity.variables, capacity.variables)),
      R_(Eigen::MatrixXd::Zero(capacity.variables, capacity.variables)),
      x_(Eigen::VectorXd::Zero(capacity.variables)),
      d_(Eigen::VectorXd::Zero(capacity.variables)),
      z_(Eigen::VectorXd::Zero(capacity.variables)),
      r_(Eigen::VectorXd::Zero(capacity.variables)),
      u_(Eigen::VectorXd::Zero(capacity.variables)),
      np_(Eigen::VectorXd::Zero(capacity.variables)),
      slack_(Eigen::VectorXd::Zero(capacity.inequalities)),
      row_norm_(Eigen::VectorXd::Zero(capacity.inequalities)),
      active_(static_cast<std::size_t>(capacity.variables), 0),
      is_active_(static_cast<std::size_t>(capacity.inequalities), 0),
      solution_(capacity) {}

Status GoldfarbIdnaniSolver::check_input(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                         const Eigen::Ref<const Eigen::VectorXd>& g,
                                         const Eigen::Ref<const Eigen::MatrixXd>& CE,
                                         const Eigen::Ref<const Eigen::VectorXd>& ce,
                                         const Eigen::Ref<const Eigen::MatrixXd>& CI,
                                         const Eigen::Ref<const Eigen::VectorXd>& ci) const {
  const Eigen::Index n = G.rows(), me = CE.rows(), mi = CI.rows();
  if (n < 1 || n > capacity_.variables || G.cols() != n || g.size() != n ||
      me > capacity_.equalities || (me > 0 && CE.cols() != n) || ce.size() != me ||
      mi > capacity_.inequalities || (mi > 0 && CI.cols() != n) || ci.size() != mi) {
    return Status::kSizeMismatch;
  }
  if (!G.allFinite() || !g.allFinite() || !CE.allFinite() || !ce.allFinite() ||
      !CI.allFinite() || !ci.allFinite()) {
    return Status::kNonFinite;
  }
  // Symmetric to 1e-12 of its largest entry: a G formed as J' W J rounds to
  // ~1e-16 relative, so anything beyond is a wrong input, not noise.
  const double scale = G.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j + 1; i < n; ++i) {
      if (std::abs(G(i, j) - G(j, i)) > 1e-12 * scale) return Status::kNotSymmetric;
    }
  }
  return Status::kOptimal;
}

bool GoldfarbIdnaniSolver::factorize(const Eigen::Ref<const Eigen::MatrixXd>& G) {
  const int n = n_;
  if (lower_triangle_is_zero(G)) {
    // Diagonal G (weighted least squares, e.g. the WBDC's QP): the recursions
    // below reduce to L = sqrt(diag G), J = 1/L with -0.0 above the diagonal
    // (their -(+0)/L), written directly so both paths give the same bits.
    for (int j = 0; j < n; ++j) {
      if (!(G(j, j) > kPivotTol * std::abs(G(j, j)))) return false;
      L_(j, j) = std::sqrt(G(j, j));
      for (int i = j + 1; i < n; ++i) L_(i, j) = 0.0;
    }
    for (int c = 0; c < n; ++c) {
      for (int i = 0; i < c; ++i) J_(c, i) = 0.0;
      J_(c, c) = 1.0 / L_(c, c);
      for (int i = c + 1; i < n; ++i) J_(c, i) = -0.0;
    }
    return true;
  }
  // Cholesky (only the lower triangle of G is read).
  const auto pivot_ok = [&](Eigen::Index j, double pivot) { return pivot > kPivotTol * std::abs(G(j, j)); };
  if (!choleskyLower(G, L_, n, pivot_ok)) return false;
  // J = L^-T (upper triangular): row c of J is column c of L^-1.
  for (int c = 0; c < n; ++c) {
    for (int i = 0; i < c; ++i) J_(c, i) = 0.0;
    J_(c, c) = 1.0 / L_(c, c);
    for (int i = c + 1; i < n; ++i) {
      double sum = 0.0;
      for (int k = c; k < i; ++k) sum += L_(i, k) * J_(c, k);
      J_(c, i) = -sum / L_(i, i);
    }
  }
  return true;
}

void GoldfarbIdnaniSolver::compute_step_directions() {
  const int n = n_, q = q_;
  for (int i = 0; i < n; ++i) d_[i] = J_.col(i).head(n).dot(np_.head(n));
  z_.head(n).noalias() = J_.block(0, q, n, n - q) * d_.segment(q, n - q);
  for (int i = q - 1; i >= 0; --i) {
    double sum = d_[i];
    for (int k = i + 1; k < q; ++k) sum -= R_(i, k) * r_[k];
    r_[i] = sum / R_(i, i);
  }
}

bool GoldfarbIdnaniSolver::add_constraint() {
  const int n = n_, q = q_;
  // Rotate d = J' n into (d_0 .. d_q, 0 .. 0); J = J Q' keeps J' n = d.
  for (int j = n - 1; j > q; --j) {
    const Givens rot = make_givens(d_[j - 1], d_[j]);
    d_[j - 1] = rot.h;
    d_[j] = 0.0;
    if (rot.s != 0.0) rotate_columns(J_, n, j - 1, j, rot);
  }
  if (std::abs(d_[q]) <= kDependenceTol * d_.head(q + 1).norm()) return false;
  R_.col(q).head(q + 1) = d_.head(q + 1);
  ++q_;
  return true;
}

void GoldfarbIdnaniSolver::drop_constraint(int k) {
  const int n = n_, q = q_;
  for (int j = k; j < q - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_[j] = active_[j + 1];
    u_[j] = u_[j + 1];
  }
  // R is now upper Hessenberg from column k on: zero its subdiagonal.
  for (int j = k; j < q - 1; ++j) {
    const Givens rot = make_givens(R_(j, j), R_(j + 1, j));
    R_(j, j) = rot.h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col < q - 1; ++col) {
      const double a = R_(j, col), b = R_(j + 1, col);
      R_(j, col) = rot.c * a + rot.s * b;
      R_(j + 1, col) = -rot.s * a + rot.c * b;
    }
    if (rot.s != 0.0) rotate_columns(J_, n, j, j + 1, rot);
  }
  --q_;
}

Result GoldfarbIdnaniSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                   const Eigen::Ref<const Eigen::VectorXd>& g,
                                   const Eigen::Ref<const Eigen::MatrixXd>& CE,
                                   const Eigen::Ref<const Eigen::VectorXd>& ce,
                                   const Eigen::Ref<const Eigen::MatrixXd>& CI,
                                   const Eigen::Ref<const Eigen::VectorXd>& ci) {
  Result result;
  result.status = check_input(G, g, CE, ce, CI, ci);
  if (result.status != Status::kOptimal) return result;
  n_ = static_cast<int>(G.rows());
  me_ = static_cast<int>(CE.rows());
  mi_ = static_cast<int>(CI.rows());
  q_ = 0;
  const int n = n_;
  if (!factorize(G)) {
    result.status = Status::kNotPositiveDefinite;
    return result;
  }

  // Unconstrained minimum x = -G^-1 g = -J J' g.
  z_.head(n).noalias() = J_.topLeftCorner(n, n).transpose() * g;
  x_.head(n).noalias() = -J_.topLeftCorner(n, n) * z_.head(n);

  auto tolerance = [&](double b, double normal_norm) {
    return kFeasibilityTol * (1.0 + std::abs(b) + normal_norm * x_.head(n).norm());
  };

  // Equalities: a full step onto each, multipliers of either sign.
  for (int i = 0; i < me_; ++i) {
    np_.head(n) = CE.row(i).transpose();
    compute_step_directions();
    const double residual = ce[i] - np_.head(n).dot(x_.head(n));
    const double outside = d_.segment(q_, n - q_).norm();
    if (outside <= kDependenceTol * d_.head(n).norm()) {
      // Dependent on the equalities already active: redundant if consistent.
      if (std::abs(residual) <= tolerance(ce[i], np_.head(n).norm())) continue;
      result.status = Status::kInfeasible;
      return result;
    }
    const double t = residual / (outside * outside);
    x_.head(n) += t * z_.head(n);
    u_.head(q_) -= t * r_.head(q_);
    u_[q_] = t;
    active_[q_] = i;
    if (!add_constraint()) {
      result.status = Status::kInfeasible;
      return result;
    }
    ++result.iterations;
  }

  for (int j = 0; j < mi_; ++j) {
    row_norm_[j] = CI.row(j).norm();
    is_active_[j] = 0;
  }

  while (true) {
    // Choose the most violated inactive inequality, violation scaled by |n|.
    slack_.head(mi_) = -ci;
    slack_.head(mi_).noalias() += CI * x_.head(n);
    int p = -1;
    double worst = 0.0;
    for (int j = 0; j < mi_; ++j) {
      if (is_active_[j] || slack_[j] >= -tolerance(ci[j], row_norm_[j])) continue;
      const double scaled = slack_[j] / row_norm_[j];
      if (p < 0 || scaled < worst) {
        p = j;
        worst = scaled;
      }
    }
    if (p < 0) break;
    if (result.iterations >= max_iterations_) {
      result.status = Status::kMaxIterations;
      return result;
    }

    np_.head(n) = CI.row(p).transpose();
    double violation = slack_[p];
    double u_plus = 0.0;  // multiplier of the constraint being added
    while (true) {
      compute_step_directions();
      const double outside = d_.segment(q_, n - q_).norm();
      const bool primal_step = outside > kDependenceTol * d_.head(n).norm();
      const double t_full = primal_step ? -violation / (outside * outside) : kInf;
      // Largest dual step keeping the active inequalities' multipliers >= 0.
      double t_partial = kInf;
      int drop = -1;
      for (int k = 0; k < q_; ++k) {
        if (active_[k] < me_ || r_[k] <= 0.0) continue;
        const double ratio = u_[k] / r_[k];
        if (ratio < t_partial) {
          t_partial = ratio;
          drop = k;
        }
      }
      if (!primal_step && drop < 0) {
        result.status = Status::kInfeasible;
        return result;
      }
      if (result.iterations >= max_iterations_) {
        result.status = Status::kMaxIterations;
        return result;
      }
      ++result.iterations;
      const double t = std::min(t_full, t_partial);
      u_.head(q_) -= t * r_.head(q_);
      u_plus += t;
      if (primal_step) x_.head(n) += t * z_.head(n);
      if (t_full <= t_partial) {
        u_[q_] = u_plus;
        active_[q_] = me_ + p;
        if (!add_constraint()) {
          result.status = Status::kInfeasible;
          return result;
        }
        is_active_[p] = 1;
        break;
      }
      is_active_[active_[drop] - me_] = 0;
      drop_constraint(drop);
      if (primal_step) violation = np_.head(n).dot(x_.head(n)) - ci[p];
    }
  }

  if (!write_solution(G, g, CE, CI)) {
    result.status = Status::kInaccurate;
    return result;
  }
  result.solution = &solution_;
  return result;
}

bool GoldfarbIdnaniSolver::write_solution(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                          const Eigen::Ref<const Eigen::VectorXd>& g,
                                          const Eigen::Ref<const Eigen::MatrixXd>& CE,
                                          const Eigen::Ref<const Eigen::MatrixXd>& CI) {
  const int n = n_;
  Solution& s = solution_;
  s.n_ = n;
  s.me_ = me_;
  s.mi_ = mi_;
  s.x_.head(n) = x_.head(n);
  s.lambda_.head(me_).setZero();
  s.mu_.head(mi_).setZero();
  s.num_active_ = 0;
  for (int k = 0; k < q_; ++k) {
    if (active_[k] < me_) {
      s.lambda_[active_[k]] = u_[k];
    } else {
      s.mu_[active_[k] - me_] = u_[k];
      s.active_inequalities_[static_cast<std::size_t>(s.num_active_++)] = active_[k] - me_;
    }
  }
  z_.head(n).noalias() = G * x_.head(n);
  s.objective_ = 0.5 * x_.head(n).dot(z_.head(n)) + g.dot(x_.head(n));

  // Stationarity: G x + g - CE' lambda - CI' mu, summed in np_ (free now).
  np_.head(n) = z_.head(n) + g;
  double magnitude = std::max(z_.head(n).lpNorm<Eigen::Infinity>(), g.lpNorm<Eigen::Infinity>());
  for (int k = 0; k < q_; ++k) {
    const int id = active_[k];
    if (id < me_) {
      np_.head(n) -= u_[k] * CE.row(id).transpose();
      magnitude = std::max(magnitude, std::abs(u_[k]) * CE.row(id).lpNorm<Eigen::Infinity>());
    } else {
      np_.head(n) -= u_[k] * CI.row(id - me_).transpose();
      magnitude = std::max(magnitude, std::abs(u_[k]) * CI.row(id - me_).lpNorm<Eigen::Infinity>());
    }
  }
  return np_.head(n).lpNorm<Eigen::Infinity>() <= kStationarityTol * magnitude;
}

}  // namespace pab::qp
