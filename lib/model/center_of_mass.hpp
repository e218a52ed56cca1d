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
// d com / dt = Jcom v; Jcom (3 x nv) -> data.comJacobian; also sets data.com.
// Runs forwardKinematics(q).
const Eigen::MatrixXd& comJacobian(const Model& model, Data& data, ConstVectorRef q);

}  // namespace pab::model
