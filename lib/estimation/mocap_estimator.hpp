#pragma once
// MoCap-fused estimator (paper Sec. V-B, case 2): the kinematics estimator
// for joints and orientation, and a Kalman filter (delayed_base_filter.hpp)
// for the translation of the IMU point, which
//  - predicts with the accelerometer, a = R f + g (f the specific force
//    rotated to the world by the estimated orientation R), as Cheetah-
//    Software's estimator does. Tracking the IMU point rather than the base
//    keeps the lever-arm terms out of the prediction (no differentiated gyro);
//  - fuses every tick the kinematic base velocity moved to the IMU point,
//    v_imu = v_base + w x R r_imu (variance kinematic_velocity_sigma^2);
//  - fuses every MoCap packet, each visible body LED mapped to the IMU point,
//    p_imu = p_led - R(t_c) (r_led - r_imu), with R the estimated orientation
//    at the capture tick and r_* offsets in the base frame (variance
//    led_sigma^2 + (orientation_sigma |r_led - r_imu|)^2).
// The base follows rigidly: p_base = p_imu - R r_imu, v_base = v_imu - w x R r_imu.
// Why the accelerometer: the kinematic velocity is wrong by up to 0.5 m/s
// while the stance load moves between the legs (the SEA springs deflect at
// ~1 rad/s, which the encoders do not see), and 2 mm LEDs alone give a
// velocity only with tens of ms of smoothing; the integrated accelerometer
// bridges the two (measured in the closed loop: see estimator_params.hpp).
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
  // IMU-point lever arm and angular velocity in the world from this tick's
  // orientation and gyro.
  void updateRigidBody(const SensorData& sensors);
  void writeState();

  MocapFusionParams params_;
  KinematicsEstimator kinematics_;
  DelayedBaseFilter filter_;
  std::vector<BodyLed> body_leds_;
  Eigen::Vector3d imu_offset_ = Eigen::Vector3d::Zero();           // [m] r_imu, base frame
  Eigen::Matrix3d imu_to_body_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gravity_ = Eigen::Vector3d(0.0, 0.0, -9.81);    // [m/s^2] the model's
  Eigen::Vector3d imu_lever_world_ = Eigen::Vector3d::Zero();      // [m] R r_imu
  Eigen::Vector3d angular_velocity_world_ = Eigen::Vector3d::Zero();  // [rad/s]
  std::size_t led_count_ = 0;
  std::vector<PositionMeasurement> measurements_;  // capacity = body LEDs
  double last_capture_time_ = -1.0;
  int dropped_packets_ = 0;
  RobotState state_;
};

}  // namespace pab::estimation
