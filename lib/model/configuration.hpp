#pragma once
// Configuration-space operations for q = [p, quat wxyz, joints] and
// v = [v_world, omega_world, joint rates] (model.hpp).

#include <Eigen/Core>

#include "model/model.hpp"

namespace pab::model {

using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
using VectorRef = Eigen::Ref<Eigen::VectorXd>;

// Base at the origin, identity orientation, joints at zero.
Eigen::VectorXd neutralConfiguration(const Model& model);

// q_out = q (+) v dt: p += v_world dt; R <- exp(omega_world dt) R (world
// angular velocity acts on the left); joints += rates dt. Position and
// orientation integrate independently because v_world is the velocity of the
// base origin itself (not of a body-fixed twist). q_out may alias q.
void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt, VectorRef q_out);

// The v with integrate(q0, v, 1) == q1 (omega from log(R1 R0^T)).
void difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1, VectorRef v_out);

// Base orientation from q (normalised).
Eigen::Quaterniond baseOrientation(ConstVectorRef q);

}  // namespace pab::model
