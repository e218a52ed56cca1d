#pragma once
// Centre of mass of the whole robot, its velocity, Jacobian and bias Jdot v.

#include "model/configuration.hpp"
#include "model/data.hpp"

namespace pab::model {

// CoM position (world) -> data.com. Runs forwardKinematics(q).
const Eigen::Vector3d& centerOfMass(const Model& model, Data& data, ConstVectorRef q);
// Also data.comVelocity and data.comJdotV. Runs forwardKinematics(q, v).
const Eigen::Vector3d& centerOfMass(const Model& model, Data& data, ConstVectorRef q,
                                    ConstVectorRef v);
// The same from forwardKinematics(q, v) already run on data.
const Eigen::Vector3d& centerOfMassFromKinematics(const Model& model, Data& data);
// Angular momentum of the whole robot about its CoM (world frame, N m s) ->
// data.centroidalAngularMomentum; also data.com and data.comVelocity. Runs
// forwardKinematics(q, v). The links' inertias only: the rotors' spin, which
// the mass matrix carries, is not in it.
const Eigen::Vector3d& centroidalAngularMomentum(const Model& model, Data& data, ConstVectorRef q,
                                                 ConstVectorRef v);
// The same from forwardKinematics(q, v) already run on data.
const Eigen::Vector3d& centroidalAngularMomentumFromKinematics(const Model& model, Data& data);
// d com / dt = Jcom v; Jcom (3 x nv) -> data.comJacobian; also sets data.com.
// Runs forwardKinematics(q).
const Eigen::MatrixXd& comJacobian(const Model& model, Data& data, ConstVectorRef q);

}  // namespace pab::model
