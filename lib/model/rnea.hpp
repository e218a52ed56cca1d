#pragma once
// Recursive Newton-Euler inverse dynamics (Featherstone, RBDA 5.3) in world
// coordinates: tau = A(q) a + b(q, v) + g(q), with the Model's gravity. Rotor
// inertia is included (as CRBA), since it is part of A. Each runs
// forwardKinematics itself.

#include "model/configuration.hpp"
#include "model/data.hpp"

namespace pab::model {

// Full inverse dynamics -> data.tau.
const Eigen::VectorXd& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                            ConstVectorRef a);
// b + g (rnea with a = 0) -> data.nonlinearEffects.
const Eigen::VectorXd& nonlinearEffects(const Model& model, Data& data, ConstVectorRef q,
                                        ConstVectorRef v);
// b + g from the placements of the last forwardKinematics on `data` (no
// kinematics pass of its own), for callers that already ran it at this q.
const Eigen::VectorXd& nonlinearEffectsFromKinematics(const Model& model, Data& data, ConstVectorRef v);
// b alone (Coriolis and centrifugal; no gravity) -> data.coriolis.
const Eigen::VectorXd& coriolisCentrifugal(const Model& model, Data& data, ConstVectorRef q,
                                           ConstVectorRef v);
// g alone (generalised gravity) -> data.gravity.
const Eigen::VectorXd& gravityForces(const Model& model, Data& data, ConstVectorRef q);

}  // namespace pab::model
