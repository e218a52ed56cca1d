#pragma once
// Oracle "estimator": the base state from the simulator's ground truth. FOR
// TESTS AND ABLATIONS ONLY (e.g. "how well would the controller do with a
// perfect base estimate?"); a real robot has no ground truth, so no paper
// experiment uses it. Same RobotState contract as the others: the planner's
// CoM state is the base (Sec. V-A), model_com the model's CoM at the estimate.
//
// The joint angles are what every estimator reads (encoder_joints.hpp): the
// motor encoders through the transmission, without the SEA spring deflection,
// as on the robot. The controller is built on them: Eq. 3 adds its increment
// to the measured angles and the servo tracks motor position, so the true
// link-side angles would put the spring deflection into the servo's error,
// kp (dq - deflection), and the loaded stance leg would give way (the body
// rolls toward the swing side: docs/pushed-seeds.md, "The oracle's joint
// angles"). The joint rates are true: the differenced encoder's quantisation
// noise is no part of a perfect estimate (and shakes Valkyrie's stiff servos
// off their feet). Joints without an encoder keep their true angles.

#include "estimation/encoder_joints.hpp"
#include "estimation/estimator.hpp"
#include "model/data.hpp"

namespace pab::estimation {

class OracleEstimator final : public Estimator {
 public:
  // `truth` must outlive the estimator; the backend refreshes it each tick.
  // `actuated_joints`: the SensorData joint entries (robot.yaml), as the
  // kinematics estimator takes them.
  OracleEstimator(const model::Model& model, const GroundTruth& truth,
                  const std::vector<std::string>& actuated_joints);

  EstimatorMode mode() const override { return EstimatorMode::Oracle; }
  void reset(const SensorData& sensors, StanceSide stance) override;
  const RobotState& update(const SensorData& sensors, StanceSide stance) override;
  const RobotState& state() const override { return state_; }

 private:
  const model::Model* model_;
  model::Data data_;  // for model_com
  const GroundTruth* truth_;
  std::vector<EncoderJoint> joints_;
  RobotState state_;
};

}  // namespace pab::estimation
