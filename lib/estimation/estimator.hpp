#pragma once
// The estimator interface: SensorData (+ the stance foot the controller's
// state machine is on) in, RobotState out. Selecting `estimator: kinematics |
// mocap | oracle` picks the implementation and changes nothing else: the
// planner and the controller read only the RobotState.
//
//   kinematics  encoders + gyro + stance-leg kinematics (kinematics_estimator.hpp)
//   mocap       kinematics fused with the body LEDs by a Kalman filter (mocap_estimator.hpp)
//   oracle      the simulator's true base state, for tests and ablations ONLY
//               (oracle_estimator.hpp); a real robot has no such input.
// All three take the joint angles from the motor encoders (encoder_joints.hpp).

#include <memory>
#include <optional>
#include <string_view>

#include "common/signals.hpp"
#include "estimation/estimator_params.hpp"
#include "estimation/robot_state.hpp"
#include "model/model.hpp"

namespace pab::estimation {

enum class EstimatorMode { Kinematics, Mocap, Oracle };
const char* toString(EstimatorMode mode);
std::optional<EstimatorMode> parseEstimatorMode(std::string_view name);

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual EstimatorMode mode() const = 0;
  // Starts a new estimate from the first tick's sensors, the base hanging from
  // the `stance` foot.
  virtual void reset(const SensorData& sensors, StanceSide stance) = 0;
  // One control tick (real-time: allocation-free). `stance` is the foot the
  // kinematics anchors to this tick; a change is a contact switch.
  virtual const RobotState& update(const SensorData& sensors, StanceSide stance) = 0;
  virtual const RobotState& state() const = 0;
};

// `truth` is required for (and only read by) the oracle; it must outlive the
// estimator and be refreshed by the backend before every update. The model
// must outlive the estimator too. Throws std::invalid_argument on a bad
// configuration (unknown frame or joint, oracle without truth, mocap without
// body LEDs).
std::unique_ptr<Estimator> makeEstimator(EstimatorMode mode, const model::Model& model,
                                         const EstimatorParams& params,
                                         const GroundTruth* truth = nullptr);

}  // namespace pab::estimation
