#pragma once
// Composite-rigid-body algorithm (Featherstone, RBDA 6.2) in world coordinates.

#include "model/configuration.hpp"
#include "model/data.hpp"

namespace pab::model {

// Joint-space mass matrix A(q), nv x nv, both triangles filled, rotor inertia
// added on the joint diagonal. Runs forwardKinematics(q) itself.
const Eigen::MatrixXd& crba(const Model& model, Data& data, ConstVectorRef q);

}  // namespace pab::model
