#pragma once
// Random strictly convex QPs for the solver tests, built so the answer is known:
// a feasible problem is made from a chosen KKT point (x*, lambda, mu), an
// infeasible one carries a Farkas certificate (y >= 0, w) with
// y' CI + w' CE = 0 and y' ci + w' ce > 0.

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace pab::qp::test {

struct RandomQp {
  Eigen::MatrixXd G, CE, CI;
  Eigen::VectorXd g, ce, ci;
  bool feasible = true;
  Eigen::VectorXd x_star;  // the optimum, when feasible
};

class RandomQpGenerator {
 public:
  explicit RandomQpGenerator(unsigned seed) : rng_(seed) {}

  int uniform_int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  Eigen::MatrixXd normal(int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal_(rng_);
    return m;
  }

  // G = M M'/n + delta I: eigenvalues in about [delta, 4 + delta].
  Eigen::MatrixXd hessian(int n) {
    const Eigen::MatrixXd M = normal(n, n);
    Eigen::MatrixXd G = M * M.transpose() / n;
    G.diagonal().array() += uniform(0.1, 1.0);
    return G;
  }

  // Optimum x*, about a third of the room (n - me) used by strictly active
  // inequalities (multiplier in [0.1, 2]), the rest inactive by a slack in
  // [0.1, 2]; every tenth problem also has weakly active ones (mu = 0).
  // density < 1 zeroes constraint entries at random and makes G diagonal:
  // structural zeros, as in the WBDC's problems.
  RandomQp feasible(int n, int me, int mi, double density = 1.0) {
    RandomQp qp;
    qp.G = hessian(n);
    qp.CE = normal(me, n);
    qp.CI = normal(mi, n);
    if (density < 1.0) {
      qp.G = Eigen::MatrixXd(qp.G.diagonal().asDiagonal());
      for (Eigen::Index i = 0; i < qp.CE.size(); ++i) {
        if (uniform(0.0, 1.0) > density) qp.CE.data()[i] = 0.0;
      }
      for (Eigen::Index i = 0; i < qp.CI.size(); ++i) {
        if (uniform(0.0, 1.0) > density) qp.CI.data()[i] = 0.0;
      }
    }
    qp.x_star = normal(n, 1);
    const Eigen::VectorXd lambda = normal(me, 1);
    Eigen::VectorXd mu = Eigen::VectorXd::Zero(mi);
    qp.ce = qp.CE * qp.x_star;
    qp.ci = qp.CI * qp.x_star;
    std::vector<int> order(static_cast<std::size_t>(mi));
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng_);
    const int active = uniform_int(0, std::min(mi, n - me));
    const bool weak = uniform_int(0, 9) == 0;
    for (int k = 0; k < mi; ++k) {
      const int j = order[static_cast<std::size_t>(k)];
      if (k < active) {
        mu[j] = (weak && k % 2 == 1) ? 0.0 : uniform(0.1, 2.0);
      } else {
        qp.ci[j] -= uniform(0.1, 2.0);
      }
    }
    qp.g = qp.CE.transpose() * lambda + qp.CI.transpose() * mu - qp.G * qp.x_star;
    return qp;
  }

  // Needs mi >= 1. The certificate uses k inequality rows (the last one made
  // to close y' CI + w' CE = 0) and all equalities.
  RandomQp infeasible(int n, int me, int mi) {
    RandomQp qp;
    qp.feasible = false;
    qp.G = hessian(n);
    qp.g = normal(n, 1);
    qp.CE = normal(me, n);
    qp.CI = normal(mi, n);
    const Eigen::VectorXd x0 = normal(n, 1);
    qp.ce = qp.CE * x0;
    qp.ci = qp.CI * x0;
    for (int j = 0; j < mi; ++j) qp.ci[j] -= uniform(0.0, 1.0);
    std::vector<int> order(static_cast<std::size_t>(mi));
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng_);
    const int k = uniform_int(1, std::min(mi, n + 1));
    const Eigen::VectorXd w = normal(me, 1);
    Eigen::VectorXd sum_rows = qp.CE.transpose() * w;  // y' CI + w' CE, so far
    double sum_rhs = w.dot(qp.ce);                       // y' ci + w' ce, so far
    for (int i = 0; i + 1 < k; ++i) {
      const int j = order[static_cast<std::size_t>(i)];
      const double y = uniform(0.2, 2.0);
      sum_rows += y * qp.CI.row(j).transpose();
      sum_rhs += y * qp.ci[j];
    }
    const int last = order[static_cast<std::size_t>(k - 1)];
    const double y_last = uniform(0.2, 2.0);
    const double margin = uniform(0.1, 1.0);
    qp.CI.row(last) = -sum_rows.transpose() / y_last;
    qp.ci[last] = (margin - sum_rhs) / y_last;
    return qp;
  }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace pab::qp::test
