#pragma once
// Composite-rigid-body algorithm (Featherstone, RBDA 6.2) in world coordinates.

#include "model/configuration.hpp"
#include "model/data.hpp"

namespace pab::model {

// Joint-space mass matrix A(q), nv x nv, both triangles filled, rotor inertia
// added on the joint diagonal. Runs forwardKinematics(q) itself.
const Eigen::MatrixXd& crba(const Model& model, Data& data, ConstVectorRef q);
// The same from the placements of the last forwardKinematics on `data` (no
// kinematics pass of its own), for callers that already ran it at this q.
const Eigen::MatrixXd& crbaFromKinematics(const Model& model, Data& data);

}  // namespace pab::model
