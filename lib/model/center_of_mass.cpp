#include "model/center_of_mass.hpp"

#include "model/kinematics.hpp"

namespace pab::model {

namespace {

void sumCenterOfMass(const Model& model, Data& data) {
  Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();
  for (const SpatialInertia& Y : data.worldInertias) firstMoment += Y.firstMoment;
  data.com = firstMoment / model.mass;
}

}  // namespace

const Eigen::Vector3d& centerOfMass(const Model& model, Data& data, ConstVectorRef q) {
  forwardKinematics(model, data, q);
  sumCenterOfMass(model, data);
  return data.com;
}

const Eigen::Vector3d& centerOfMass(const Model& model, Data& data, ConstVectorRef q,
                                    ConstVectorRef v) {
  forwardKinematics(model, data, q, v);
  return centerOfMassFromKinematics(model, data);
}

const Eigen::Vector3d& centerOfMassFromKinematics(const Model& model, Data& data) {
  sumCenterOfMass(model, data);
  // m v_c = m v_O + w x h; m a_c = m a_O + alpha x h + w x (m v_O + w x h),
  // summed over bodies (world origin, classical accelerations at dv/dt = 0).
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  Eigen::Vector3d massAcceleration = Eigen::Vector3d::Zero();
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const SpatialInertia& Y = data.worldInertias[b];
    const Vector6d& vel = data.velocities[b];
    const Vector6d& acc = data.biasAccelerations[b];
    const Eigen::Vector3d w = vel.tail<3>();
    const Eigen::Vector3d bodyMomentum = Y.mass * vel.head<3>() + w.cross(Y.firstMoment);
    momentum += bodyMomentum;
    massAcceleration += Y.mass * acc.head<3>() + acc.tail<3>().cross(Y.firstMoment) +
                        w.cross(bodyMomentum);
  }
  data.comVelocity = momentum / model.mass;
  data.comJdotV = massAcceleration / model.mass;
  return data.com;
}

const Eigen::Vector3d& centroidalAngularMomentum(const Model& model, Data& data, ConstVectorRef q,
                                                 ConstVectorRef v) {
  forwardKinematics(model, data, q, v);
  return centroidalAngularMomentumFromKinematics(model, data);
}

const Eigen::Vector3d& centroidalAngularMomentumFromKinematics(const Model& model, Data& data) {
  centerOfMassFromKinematics(model, data);
  // Spatial momentum about the world origin, then shifted to the CoM.
  Vector6d total = Vector6d::Zero();
  for (std::size_t b = 0; b < model.bodies.size(); ++b) total += data.worldInertias[b] * data.velocities[b];
  data.centroidalAngularMomentum = total.tail<3>() - data.com.cross(total.head<3>());
  return data.centroidalAngularMomentum;
}

const Eigen::MatrixXd& comJacobian(const Model& model, Data& data, ConstVectorRef q) {
  forwardKinematics(model, data, q);
  // Subtree mass and first moment (the composite inertias' linear part).
  const std::size_t bodyCount = model.bodies.size();
  for (std::size_t b = 0; b < bodyCount; ++b) {
    data.compositeInertias[b].mass = data.worldInertias[b].mass;
    data.compositeInertias[b].firstMoment = data.worldInertias[b].firstMoment;
  }
  Eigen::MatrixXd& J = data.comJacobian;
  const double inverseMass = 1.0 / model.mass;
  for (std::size_t b = bodyCount - 1; b > 0; --b) {
    const Joint& joint = model.joints[b - 1];
    SpatialInertia& sub = data.compositeInertias[b];
    SpatialInertia& parent = data.compositeInertias[static_cast<std::size_t>(joint.parentBody)];
    parent.mass += sub.mass;
    parent.firstMoment += sub.firstMoment;
    // Joint motion moves the subtree's mass: m_sub v_O + w x h_sub.
    const Vector6d& S = data.jointSubspaces[b];
    J.col(joint.vIndex) = inverseMass * (sub.mass * S.head<3>() + S.tail<3>().cross(sub.firstMoment));
  }
  data.com = data.compositeInertias[0].firstMoment * inverseMass;
  J.block<3, 3>(0, 0).setIdentity();
  J.block<3, 3>(0, 3) = skew(data.bodyPlacements[0].translation - data.com);
  return J;
}

}  // namespace pab::model
