#pragma once
// World-aligned Jacobians of frames and points, and their bias terms Jdot v.
// Call forwardKinematics(q) first (forwardKinematics(q, v) for JdotV).

#include "model/kinematics.hpp"

namespace pab::model {

using MatrixRef = Eigen::Ref<Eigen::MatrixXd>;

// J (6 x nv): rows [linear velocity of the frame origin; angular velocity],
// both in world coordinates. Columns outside the frame's chain are zeroed.
void frameJacobian(const Model& model, const Data& data, int frame, MatrixRef J);
// J (3 x nv): world linear velocity of the point given in `frame` coordinates.
void pointJacobian(const Model& model, const Data& data, int frame,
                   const Eigen::Vector3d& pointInFrame, MatrixRef J);

// dJ/dt v for the frame: [classical linear acceleration of the origin;
// angular acceleration] at dv/dt = 0, world frame (no gravity). Both read
// data.biasAccelerations, which only forwardKinematics(q, v) writes: after
// rnea, nonlinearEffects or crba at another (q, v) they still hold the old
// state's terms while the placements are the new ones. Nothing checks this;
// call forwardKinematics(q, v) again first.
Vector6d frameJdotV(const Model& model, const Data& data, int frame);
// dJ/dt v for the point (classical acceleration at dv/dt = 0).
Eigen::Vector3d pointJdotV(const Model& model, const Data& data, int frame,
                           const Eigen::Vector3d& pointInFrame);

}  // namespace pab::model
