#pragma once
// Random floating-base states in PAB's convention (model/model.hpp).

#include <random>

#include <Eigen/Geometry>

#include "model/model.hpp"

namespace pab::test {

struct RandomState {
  Eigen::VectorXd q, v, a;
};

// Base position in [-1, 1]^3 m, uniform random orientation, base twist and
// joint rates in [-2, 2] (m/s, rad/s), joint positions in [-pi, pi] rad
// (prismatic [-0.5, 0.5] m), accelerations in [-5, 5].
inline RandomState randomState(const pab::model::Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto vec = [&](int n, double scale) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x[i] = scale * unit(rng);
    return x;
  };
  RandomState s;
  s.q.resize(model.nq);
  s.q.head<3>() = vec(3, 1.0);
  Eigen::Quaterniond quat;
  do {
    quat = Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng));
  } while (quat.norm() < 0.1 || quat.norm() > 1.0);
  quat.normalize();
  s.q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  for (const auto& joint : model.joints) {
    const bool prismatic = joint.type == pab::model::JointType::Prismatic;
    s.q[joint.qIndex] = (prismatic ? 0.5 : M_PI) * unit(rng);
  }
  s.v = vec(model.nv, 2.0);
  s.a = vec(model.nv, 5.0);
  return s;
}

}  // namespace pab::test
