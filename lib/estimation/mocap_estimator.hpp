#pragma once
// MoCap-fused estimator (paper Sec. V-B, case 2): the kinematics estimator
// for joints and orientation, and a Kalman filter (delayed_base_filter.hpp)
// for the base translation that fuses
//  - every tick, the kinematic base velocity (variance kinematic_velocity_sigma^2);
//  - every MoCap packet, each visible body LED mapped to a base position,
//    p_base = p_led - R(t_c) r_led, with R the estimated orientation at the
//    capture tick and r_led the LED's offset in the base frame (variance
//    led_sigma^2 + (orientation_sigma |r_led|)^2).
// The planner sees the fused base (q.head<3>(), v.head<3>(), com_*); the
// kinematics-only base stays in kinematic_base_* for logging (Fig. 7(c)).
//
// Occlusion: an LED reported invisible (or non-finite) contributes nothing, as
// if it did not exist, never a stale value. Latency: a packet carries its
// capture time (SensorData::mocap_time) and is fused there, the ticks since
// re-filtered. Packets must arrive in capture order; one whose stamp is not
// newer than the last fused, or older than the history, is dropped.
// Leg LEDs are not fused: mapping them to the base needs the leg kinematics,
// whose errors (spring deflection, passive-ankle roll) the MoCap is there to
// remove. The three body LEDs of Mercury suffice (facts).
//
// The release's filter ran and was logged but its output never reached the
// planner (facts); here the fused state is what update() returns.

#include <vector>

#include "estimation/delayed_base_filter.hpp"
#include "estimation/kinematics_estimator.hpp"

namespace pab::estimation {

// Frames whose name contains `pattern`, sorted by name (the simulator's LED
// column order, sim::MocapParams::led_name_pattern).
std::vector<std::string> ledFramesMatching(const model::Model& model, std::string_view pattern);

class MocapEstimator final : public Estimator {
 public:
  MocapEstimator(const model::Model& model, const EstimatorParams& params);

  EstimatorMode mode() const override { return EstimatorMode::Mocap; }
  void reset(const SensorData& sensors, StanceSide stance) override;
  const RobotState& update(const SensorData& sensors, StanceSide stance) override;
  const RobotState& state() const override { return state_; }

  const DelayedBaseFilter& filter() const { return filter_; }
  const KinematicsEstimator& kinematics() const { return kinematics_; }
  int droppedPackets() const { return dropped_packets_; }

 private:
  struct BodyLed {
    int column;             // index in SensorData::leds
    Eigen::Vector3d offset;  // [m] in the base frame
    double variance;         // [m^2]
  };

  void fusePacket(const SensorData& sensors);
  void writeState();

  MocapFusionParams params_;
  KinematicsEstimator kinematics_;
  DelayedBaseFilter filter_;
  std::vector<BodyLed> body_leds_;
  std::size_t led_count_ = 0;
  std::vector<PositionMeasurement> measurements_;  // capacity = body LEDs
  double last_capture_time_ = -1.0;
  int dropped_packets_ = 0;
  RobotState state_;
};

}  // namespace pab::estimation
