#include "estimation/mocap_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pab::estimation {

std::vector<std::string> ledFramesMatching(const model::Model& model, std::string_view pattern) {
  std::vector<std::string> names;
  for (const model::Frame& frame : model.frames)
    if (frame.name.find(pattern) != std::string::npos) names.push_back(frame.name);
  std::sort(names.begin(), names.end());
  return names;
}

MocapEstimator::MocapEstimator(const model::Model& model, const EstimatorParams& params)
    : params_(params.mocap),
      kinematics_(model, params.kinematics),
      filter_(params.mocap.acceleration_psd, params.mocap.history_ticks) {
  if (!(params_.led_sigma > 0.0) || !(params_.kinematic_velocity_sigma > 0.0) ||
      params_.orientation_sigma < 0.0 || params_.acceleration_psd < 0.0 ||
      !(params_.initial_position_sigma > 0.0) || !(params_.initial_velocity_sigma > 0.0))
    throw std::invalid_argument("estimator: MoCap fusion sigmas must be > 0 (orientation_sigma, acceleration_psd >= 0)");
  const std::vector<std::string> leds =
      params_.led_frames.empty() ? ledFramesMatching(model, params_.led_name_pattern) : params_.led_frames;
  led_count_ = leds.size();
  const std::optional<int> imu = model.findFrame(params.kinematics.imu_frame);
  if (!imu || model.frames[static_cast<std::size_t>(*imu)].body != 0)
    throw std::invalid_argument("estimator: mocap mode needs the IMU frame '" + params.kinematics.imu_frame +
                                "' on the base body of '" + model.name + "'");
  imu_offset_ = model.frames[static_cast<std::size_t>(*imu)].placementInBody.translation;
  imu_to_body_ = model.frames[static_cast<std::size_t>(*imu)].placementInBody.rotation;
  gravity_ = model.gravity;
  for (std::size_t column = 0; column < leds.size(); ++column) {
    const std::optional<int> frame = model.findFrame(leds[column]);
    if (!frame) throw std::invalid_argument("estimator: no LED frame '" + leds[column] + "' in model '" + model.name + "'");
    const model::Frame& f = model.frames[static_cast<std::size_t>(*frame)];
    if (f.body != 0) continue;  // leg LED (see header)
    const Eigen::Vector3d offset = f.placementInBody.translation - imu_offset_;  // IMU point to LED
    const double tilt = params_.orientation_sigma * offset.norm();
    body_leds_.push_back({static_cast<int>(column), offset, params_.led_sigma * params_.led_sigma + tilt * tilt});
  }
  if (body_leds_.empty())
    throw std::invalid_argument("estimator: mocap mode needs at least one LED on the base body of '" + model.name + "'");
  measurements_.reserve(body_leds_.size());
  state_.resize(model.nq, model.nv);
}

void MocapEstimator::reset(const SensorData& sensors, StanceSide stance) {
  if (!sensors.leds.empty() && sensors.leds.size() != led_count_)
    throw std::invalid_argument("estimator: SensorData has " + std::to_string(sensors.leds.size()) +
                                " LEDs, the estimator expects " + std::to_string(led_count_));
  kinematics_.reset(sensors, stance);
  updateRigidBody(sensors);
  filter_.reset(sensors.time, kinematics_.state().kinematic_base_position + imu_lever_world_,
                kinematics_.state().kinematic_base_velocity + angular_velocity_world_.cross(imu_lever_world_),
                params_.initial_position_sigma * params_.initial_position_sigma,
                params_.initial_velocity_sigma * params_.initial_velocity_sigma,
                kinematics_.orientation().toRotationMatrix());
  last_capture_time_ = -std::numeric_limits<double>::infinity();
  dropped_packets_ = 0;
  state_.mocap_capture_time = -1.0;
  state_.mocap_leds_fused = 0;
  if (sensors.mocap_time >= 0.0) fusePacket(sensors);
  writeState();
}

const RobotState& MocapEstimator::update(const SensorData& sensors, StanceSide stance) {
  const RobotState& kin = kinematics_.update(sensors, stance);
  updateRigidBody(sensors);
  const Eigen::Matrix3d R = kinematics_.orientation().toRotationMatrix();
  const Eigen::Vector3d acceleration = R * (imu_to_body_ * sensors.imu.linear_acceleration) + gravity_;
  const double velocity_variance = params_.kinematic_velocity_sigma * params_.kinematic_velocity_sigma;
  filter_.advance(sensors.time, acceleration,
                  kin.kinematic_base_velocity + angular_velocity_world_.cross(imu_lever_world_),
                  velocity_variance, R);
  if (sensors.mocap_time >= 0.0 && sensors.mocap_time > last_capture_time_) fusePacket(sensors);
  writeState();
  return state_;
}

void MocapEstimator::fusePacket(const SensorData& sensors) {
  const double capture_time = sensors.mocap_time;
  last_capture_time_ = capture_time;
  const DelayedBaseFilter::Tick* tick = filter_.tickFor(capture_time);
  if (tick == nullptr || sensors.leds.size() != led_count_) {
    ++dropped_packets_;
    return;
  }
  measurements_.clear();
  for (const BodyLed& led : body_leds_) {
    const LedReading& reading = sensors.leds[static_cast<std::size_t>(led.column)];
    if (!reading.visible || !reading.position.allFinite()) continue;
    measurements_.push_back({reading.position - tick->base_rotation * led.offset, led.variance});
  }
  if (measurements_.empty()) return;  // all occluded: nothing to fuse
  filter_.correct(capture_time, measurements_);
  state_.mocap_capture_time = capture_time;
  state_.mocap_leds_fused = static_cast<int>(measurements_.size());
}

void MocapEstimator::updateRigidBody(const SensorData& sensors) {
  const Eigen::Matrix3d R = kinematics_.orientation().toRotationMatrix();
  imu_lever_world_ = R * imu_offset_;
  angular_velocity_world_ = R * (imu_to_body_ * sensors.imu.angular_velocity);
}

void MocapEstimator::writeState() {
  const RobotState& kin = kinematics_.state();
  const BaseKalmanFilter& fused = filter_.current();
  const double capture_time = state_.mocap_capture_time;
  const int leds_fused = state_.mocap_leds_fused;
  state_.time = kin.time;
  state_.stance = kin.stance;
  state_.q = kin.q;
  state_.v = kin.v;
  const Eigen::Vector3d base_position = fused.position() - imu_lever_world_;
  const Eigen::Vector3d base_velocity = fused.velocity() - angular_velocity_world_.cross(imu_lever_world_);
  state_.q.head<3>() = base_position;
  state_.v.head<3>() = base_velocity;
  state_.com_position = base_position;
  state_.com_velocity = base_velocity;
  state_.model_com = kin.model_com - kin.kinematic_base_position + base_position;
  state_.kinematic_base_position = kin.kinematic_base_position;
  state_.kinematic_base_velocity = kin.kinematic_base_velocity;
  state_.mocap_capture_time = capture_time;
  state_.mocap_leds_fused = leds_fused;
}

}  // namespace pab::estimation
