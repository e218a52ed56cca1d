#pragma once
// Random joint-task targets around a configuration, for the WBDC's tests.

#include <random>

#include <Eigen/Core>

#include "model/model.hpp"

namespace pab::test {

struct JointTask {
  Eigen::VectorXd q_d, v_d, a_d;  // nq, nv, nv
};

// q_d: q with each joint moved by up to 0.05 rad; v_d up to 0.3 (m/s, rad/s)
// and a_d up to 2 (m/s^2, rad/s^2) per coordinate, uniform, drawn in that order.
inline JointTask randomJointTask(const pab::model::Model& model, const Eigen::VectorXd& q, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  JointTask t;
  t.q_d = q;
  for (int j = 0; j < model.nj; ++j) t.q_d[7 + j] += 0.05 * u(rng);
  t.v_d = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return 0.3 * u(rng); });
  t.a_d = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return 2.0 * u(rng); });
  return t;
}

}  // namespace pab::test
