#pragma once
// The model component in one include: Model/Data, URDF loading, configuration
// helpers, kinematics, Jacobians, CRBA, RNEA and centre of mass.
//
//   auto model = pab::model::loadUrdf("robots/mercury/mercury.urdf", options);
//   pab::model::Data data(model);
//   const auto& A = pab::model::crba(model, data, q);
//   const auto& h = pab::model::nonlinearEffects(model, data, q, v);

#include "model/center_of_mass.hpp"
#include "model/configuration.hpp"
#include "model/crba.hpp"
#include "model/data.hpp"
#include "model/jacobians.hpp"
#include "model/kinematics.hpp"
#include "model/model.hpp"
#include "model/rnea.hpp"
#include "model/urdf_loader.hpp"
