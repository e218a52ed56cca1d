#include "estimation/oracle_estimator.hpp"

#include <stdexcept>
#include <string>

#include "model/center_of_mass.hpp"

namespace pab::estimation {

OracleEstimator::OracleEstimator(const model::Model& model, const GroundTruth& truth,
                                 const std::vector<std::string>& actuated_joints)
    : model_(&model), data_(model), truth_(&truth), joints_(encoderJoints(model, actuated_joints)) {
  state_.resize(model.nq, model.nv);
}

void OracleEstimator::reset(const SensorData& sensors, StanceSide stance) {
  if (truth_->q.size() != state_.q.size() || truth_->v.size() != state_.v.size())
    throw std::invalid_argument("estimator: ground truth has nq " + std::to_string(truth_->q.size()) +
                                ", the model " + std::to_string(state_.q.size()));
  requireEncoderJoints(sensors, joints_);
  update(sensors, stance);
}

const RobotState& OracleEstimator::update(const SensorData& sensors, StanceSide stance) {
  const GroundTruth& truth = *truth_;
  state_.time = sensors.time;
  state_.stance = stance;
  state_.q = truth.q;
  state_.v = truth.v;
  writeEncoderAngles(sensors, joints_, state_.q);
  state_.com_position = truth.q.head<3>();
  state_.com_velocity = truth.v.head<3>();
  state_.model_com = model::centerOfMass(*model_, data_, state_.q);  // the model at this estimate, as the others
  state_.kinematic_base_position = truth.q.head<3>();
  state_.kinematic_base_velocity = truth.v.head<3>();
  return state_;
}

}  // namespace pab::estimation
