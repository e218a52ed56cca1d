#include "model/jacobians.hpp"

namespace pab::model {

namespace {

// Columns of the chain from `body` to the root for the point x (world).
template <int Rows>
void chainJacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& x,
                   MatrixRef J) {
  J.setZero();
  // Base: v_x = v_world + w x (x - p_base).
  J.template block<3, 3>(0, 0).setIdentity();
  J.template block<3, 3>(0, 3) = skew(data.bodyPlacements[0].translation - x);
  if constexpr (Rows == 6) J.template block<3, 3>(3, 3).setIdentity();
  for (int b = body; b > 0; b = model.bodies[static_cast<std::size_t>(b)].parent) {
    const Vector6d& S = data.jointSubspaces[static_cast<std::size_t>(b)];
    const int column = model.joints[static_cast<std::size_t>(b - 1)].vIndex;
    J.template block<3, 1>(0, column) = S.head<3>() + S.tail<3>().cross(x);
    if constexpr (Rows == 6) J.template block<3, 1>(3, column) = S.tail<3>();
  }
}

// Classical acceleration of the world point x on `body` at dv/dt = 0:
// a_x = a_O + alpha x x + w x v_x.
Eigen::Vector3d biasAccelerationAt(const Data& data, int body, const Eigen::Vector3d& x) {
  const Vector6d& v = data.velocities[static_cast<std::size_t>(body)];
  const Vector6d& a = data.biasAccelerations[static_cast<std::size_t>(body)];
  const Eigen::Vector3d w = v.tail<3>();
  return a.head<3>() + a.tail<3>().cross(x) + w.cross(v.head<3>() + w.cross(x));
}

}  // namespace

void frameJacobian(const Model& model, const Data& data, int frame, MatrixRef J) {
  const auto f = static_cast<std::size_t>(frame);
  chainJacobian<6>(model, data, model.frames[f].body, data.framePlacements[f].translation, J);
}

void pointJacobian(const Model& model, const Data& data, int frame,
                   const Eigen::Vector3d& pointInFrame, MatrixRef J) {
  const auto f = static_cast<std::size_t>(frame);
  chainJacobian<3>(model, data, model.frames[f].body, data.framePlacements[f].act(pointInFrame), J);
}

Vector6d frameJdotV(const Model& model, const Data& data, int frame) {
  const auto f = static_cast<std::size_t>(frame);
  const int body = model.frames[f].body;
  Vector6d out;
  out.head<3>() = biasAccelerationAt(data, body, data.framePlacements[f].translation);
  out.tail<3>() = data.biasAccelerations[static_cast<std::size_t>(body)].tail<3>();
  return out;
}

Eigen::Vector3d pointJdotV(const Model& model, const Data& data, int frame,
                           const Eigen::Vector3d& pointInFrame) {
  const auto f = static_cast<std::size_t>(frame);
  return biasAccelerationAt(data, model.frames[f].body, data.framePlacements[f].act(pointInFrame));
}

}  // namespace pab::model
