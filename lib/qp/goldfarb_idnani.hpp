#pragma once
// Dense strictly convex QP by the Goldfarb-Idnani dual active-set method
// (D. Goldfarb, A. Idnani, "A numerically stable dual method for solving
// strictly convex quadratic programs", Math. Programming 27, 1983):
//
//   min 1/2 x' G x + g' x   s.t.   CE x = ce,   CI x >= ci
//
// G must be symmetric positive definite. The method starts from the
// unconstrained minimum -G^-1 g and adds violated constraints one at a time,
// dropping those whose multipliers would turn negative, so every iterate is
// dual feasible. It keeps J = L^-T Q (G = L L', L^-1 N = Q [R; 0] for the
// active constraint normals N) and the triangular R, updated by Givens
// rotations on every add and drop.
//
// A solve that ends with a stationarity residual too large to trust (an
// ill-conditioned G) reports Status::kInaccurate instead of kOptimal.
//
// All workspace is sized in the constructor; solve() never allocates when its
// arguments are plain Eigen matrices/vectors or contiguous-column blocks of
// them (anything an Eigen::Ref binds without a copy).

#include <span>
#include <vector>

#include <Eigen/Core>

#include "qp/status.hpp"

namespace pab::qp {

// Largest problem a solver instance accepts.
struct Capacity {
  int variables = 0;
  int equalities = 0;
  int inequalities = 0;
};

// A view of the last optimal solve; valid until the next solve() on the same
// solver. Only reachable through Result::solution, which is null unless the
// solve was optimal.
class Solution {
 public:
  Eigen::VectorBlock<const Eigen::VectorXd> x() const { return x_.head(n_); }
  // Multipliers with G x + g = CE' lambda + CI' mu, mu >= 0 (zero when inactive).
  Eigen::VectorBlock<const Eigen::VectorXd> equality_multipliers() const {
    return lambda_.head(me_);
  }
  Eigen::VectorBlock<const Eigen::VectorXd> inequality_multipliers() const {
    return mu_.head(mi_);
  }
  // Indices (rows of CI) of the inequalities active at the solution.
  std::span<const int> active_inequalities() const {
    return {active_inequalities_.data(), static_cast<std::size_t>(num_active_)};
  }
  double objective() const { return objective_; }

 private:
  friend class GoldfarbIdnaniSolver;
  explicit Solution(const Capacity& capacity);

  int n_ = 0, me_ = 0, mi_ = 0, num_active_ = 0;
  double objective_ = 0.0;
  Eigen::VectorXd x_, lambda_, mu_;
  std::vector<int> active_inequalities_;
};

struct Result {
  Status status = Status::kSizeMismatch;
  int iterations = 0;                  // constraint additions + removals
  const Solution* solution = nullptr;  // non-null exactly when status == kOptimal

  bool optimal() const { return solution != nullptr; }
};

class GoldfarbIdnaniSolver {
 public:
  explicit GoldfarbIdnaniSolver(const Capacity& capacity);

  // Iteration limit (additions + removals of constraints). The default,
  // 50 + 10 (me + mi) of the capacity, is far above the one add per
  // constraint plus a few drops a well-posed problem needs. The equalities
  // are added first, once each and never dropped, without looking at the
  // limit (that phase ends after me steps); their additions count, and the
  // limit stops the inequality phase that follows.
  void set_max_iterations(int max_iterations) { max_iterations_ = max_iterations; }
  int max_iterations() const { return max_iterations_; }
  const Capacity& capacity() const { return capacity_; }

  // CE and CI have one row per constraint; either may have zero rows. Only
  // the problem's own sizes are used, so one solver serves every problem up
  // to its capacity.
  [[nodiscard]] Result solve(const Eigen::Ref<const Eigen::MatrixXd>& G,
                             const Eigen::Ref<const Eigen::VectorXd>& g,
                             const Eigen::Ref<const Eigen::MatrixXd>& CE,
                             const Eigen::Ref<const Eigen::VectorXd>& ce,
                             const Eigen::Ref<const Eigen::MatrixXd>& CI,
                             const Eigen::Ref<const Eigen::VectorXd>& ci);

 private:
  Status check_input(const Eigen::Ref<const Eigen::MatrixXd>& G,
                     const Eigen::Ref<const Eigen::VectorXd>& g,
                     const Eigen::Ref<const Eigen::MatrixXd>& CE,
                     const Eigen::Ref<const Eigen::VectorXd>& ce,
                     const Eigen::Ref<const Eigen::MatrixXd>& CI,
                     const Eigen::Ref<const Eigen::VectorXd>& ci) const;
  // G = L L' into L_, then J_ = L^-T. False when G is not positive definite.
  bool factorize(const Eigen::Ref<const Eigen::MatrixXd>& G);
  // d = J' n, z = J2 J2' n (primal step), r = R^-1 J1' n (dual step).
  void compute_step_directions();
  // Appends np_ to the active set (Givens on d_ and J_); false if dependent.
  bool add_constraint();
  // Removes the active constraint at position k, restoring R to triangular.
  void drop_constraint(int k);
  // Fills solution_; false when the stationarity residual is too large to
  // trust the answer (kStationarityTol in the .cpp).
  bool write_solution(const Eigen::Ref<const Eigen::MatrixXd>& G,
                      const Eigen::Ref<const Eigen::VectorXd>& g,
                      const Eigen::Ref<const Eigen::MatrixXd>& CE,
                      const Eigen::Ref<const Eigen::MatrixXd>& CI);

  Capacity capacity_;
  int max_iterations_;
  int n_ = 0, me_ = 0, mi_ = 0;
  int q_ = 0;  // active set size

  Eigen::MatrixXd L_;  // Cholesky factor of G (lower)
  Eigen::MatrixXd J_;  // L^-T Q
  Eigen::MatrixXd R_;  // upper triangular, q x q in use
  Eigen::VectorXd x_, d_, z_, r_, u_, np_, slack_, row_norm_;
  std::vector<int> active_;           // constraint ids: i < me equality, me + j inequality j
  std::vector<char> is_active_;       // per inequality
  Solution solution_;
};

}  // namespace pab::qp
