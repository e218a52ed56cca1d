#pragma once
// Oracle "estimator": copies the simulator's ground truth. FOR TESTS AND
// ABLATIONS ONLY (e.g. "how well would the controller do with perfect
// state?"); a real robot has no ground truth, so no paper experiment uses it.
// Same RobotState contract as the others: the planner's CoM state is the base
// (Sec. V-A), model_com is the true CoM.

#include "estimation/estimator.hpp"

namespace pab::estimation {

class OracleEstimator final : public Estimator {
 public:
  // `truth` must outlive the estimator; the backend refreshes it each tick.
  OracleEstimator(const model::Model& model, const GroundTruth& truth);

  EstimatorMode mode() const override { return EstimatorMode::Oracle; }
  void reset(const SensorData& sensors, StanceSide stance) override;
  const RobotState& update(const SensorData& sensors, StanceSide stance) override;
  const RobotState& state() const override { return state_; }

 private:
  const GroundTruth* truth_;
  RobotState state_;
};

}  // namespace pab::estimation
