#include "estimation/estimator.hpp"

#include <stdexcept>

#include "estimation/kinematics_estimator.hpp"
#include "estimation/mocap_estimator.hpp"
#include "estimation/oracle_estimator.hpp"

namespace pab::estimation {

const char* toString(EstimatorMode mode) {
  switch (mode) {
    case EstimatorMode::Kinematics: return "kinematics";
    case EstimatorMode::Mocap: return "mocap";
    case EstimatorMode::Oracle: return "oracle";
  }
  return "?";
}

std::optional<EstimatorMode> parseEstimatorMode(std::string_view name) {
  for (EstimatorMode mode : {EstimatorMode::Kinematics, EstimatorMode::Mocap, EstimatorMode::Oracle})
    if (name == toString(mode)) return mode;
  return std::nullopt;
}

std::unique_ptr<Estimator> makeEstimator(EstimatorMode mode, const model::Model& model,
                                         const EstimatorParams& params, const GroundTruth* truth) {
  switch (mode) {
    case EstimatorMode::Kinematics: return std::make_unique<KinematicsEstimator>(model, params.kinematics);
    case EstimatorMode::Mocap: return std::make_unique<MocapEstimator>(model, params);
    case EstimatorMode::Oracle:
      if (truth == nullptr)
        throw std::invalid_argument("estimator: oracle needs ground truth (simulation backend only)");
      return std::make_unique<OracleEstimator>(model, *truth, params.kinematics.actuated_joints);
  }
  throw std::invalid_argument("estimator: unknown mode");
}

}  // namespace pab::estimation
