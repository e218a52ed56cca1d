#include "model/configuration.hpp"

#include <cmath>

namespace pab::model {

Eigen::VectorXd neutralConfiguration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q[3] = 1.0;
  return q;
}

Eigen::Quaterniond baseOrientation(ConstVectorRef q) {
  return Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
}

void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt, VectorRef q_out) {
  const Eigen::Vector3d rotation = v.segment<3>(3) * dt;
  const double angle = rotation.norm();
  const Eigen::Quaterniond step =
      angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation / angle))
                  : Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond orientation = (step * baseOrientation(q)).normalized();
  q_out.head<3>() = q.head<3>() + v.head<3>() * dt;
  q_out[3] = orientation.w();
  q_out[4] = orientation.x();
  q_out[5] = orientation.y();
  q_out[6] = orientation.z();
  q_out.tail(model.nj) = q.tail(model.nj) + v.tail(model.nj) * dt;
}

void difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1, VectorRef v_out) {
  v_out.head<3>() = q1.head<3>() - q0.head<3>();
  // Eigen's angle-axis of a quaternion uses |w|: the angle is in [0, pi], so
  // this is already the shortest rotation (q and -q are the same rotation).
  const Eigen::AngleAxisd delta(baseOrientation(q1) * baseOrientation(q0).conjugate());
  v_out.segment<3>(3) = delta.axis() * delta.angle();
  v_out.tail(model.nj) = q1.tail(model.nj) - q0.tail(model.nj);
}

}  // namespace pab::model
