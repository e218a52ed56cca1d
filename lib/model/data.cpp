#include "model/data.hpp"

namespace pab::model {

Data::Data(const Model& model)
    : bodyPlacements(model.bodies.size()),
      framePlacements(model.frames.size()),
      jointSubspaces(model.bodies.size(), Vector6d::Zero()),
      worldInertias(model.bodies.size()),
      velocities(model.bodies.size(), Vector6d::Zero()),
      biasAccelerations(model.bodies.size(), Vector6d::Zero()),
      compositeInertias(model.bodies.size()),
      accelerations(model.bodies.size(), Vector6d::Zero()),
      forces(model.bodies.size(), Vector6d::Zero()),
      massMatrix(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      tau(Eigen::VectorXd::Zero(model.nv)),
      nonlinearEffects(Eigen::VectorXd::Zero(model.nv)),
      coriolis(Eigen::VectorXd::Zero(model.nv)),
      gravity(Eigen::VectorXd::Zero(model.nv)),
      comJacobian(Eigen::MatrixXd::Zero(3, model.nv)) {}

}  // namespace pab::model
