#include "estimation/kinematics_estimator.hpp"

#include <stdexcept>
#include <string>

#include "estimation/orientation.hpp"
#include "model/center_of_mass.hpp"
#include "model/jacobians.hpp"

namespace pab::estimation {

namespace {

int requireFrame(const model::Model& model, const std::string& name, const char* what) {
  const std::optional<int> frame = model.findFrame(name);
  if (!frame) throw std::invalid_argument(std::string("estimator: no ") + what + " frame '" + name + "' in model '" + model.name + "'");
  return *frame;
}

}  // namespace

KinematicsEstimator::KinematicsEstimator(const model::Model& model,
                                         const KinematicsEstimatorParams& params)
    : model_(&model), params_(params), data_(model) {
  if (params_.alignment_samples < 1)
    throw std::invalid_argument("estimator: alignment_samples must be >= 1");
  joints_ = encoderJoints(model, params_.actuated_joints);
  for (int side = 0; side < 2; ++side)
    foot_frame_[static_cast<std::size_t>(side)] = requireFrame(model, params_.foot_frames[static_cast<std::size_t>(side)], "foot");
  const model::Frame& imu = model.frames[static_cast<std::size_t>(requireFrame(model, params_.imu_frame, "IMU"))];
  if (imu.body != 0) throw std::invalid_argument("estimator: IMU frame '" + params_.imu_frame + "' is not on the base body");
  imu_to_body_ = imu.placementInBody.rotation;

  q_origin_ = Eigen::VectorXd::Zero(model.nq);
  q_origin_[3] = 1.0;
  qdot_joints_ = Eigen::VectorXd::Zero(model.nj);
  foot_jacobian_ = Eigen::MatrixXd::Zero(3, model.nv);
  state_.resize(model.nq, model.nv);
}

void KinematicsEstimator::readJoints(const SensorData& sensors) {
  writeEncoderAngles(sensors, joints_, q_origin_);
  for (std::size_t i = 0; i < joints_.size(); ++i)  // v: 6 free-flyer rates, then the joints
    qdot_joints_[joints_[i].v_index - 6] = sensors.motor_velocity[static_cast<Eigen::Index>(i)];
}

void KinematicsEstimator::updateOrientation(const SensorData& sensors, double dt) {
  const Eigen::Vector3d gyro_body = imu_to_body_ * sensors.imu.angular_velocity;
  if (aligning()) {
    accel_sum_ += imu_to_body_ * sensors.imu.linear_acceleration;
    ++alignment_count_;
    orientation_ = orientationFromGravity(accel_sum_ / alignment_count_, params_.initial_yaw);
  } else {
    orientation_ = integrateBodyRate(orientation_, 0.5 * (previous_gyro_body_ + gyro_body), dt);
  }
  previous_gyro_body_ = gyro_body;
}

void KinematicsEstimator::computeKinematics() {
  q_origin_.head<3>().setZero();
  q_origin_.segment<4>(3) << orientation_.w(), orientation_.x(), orientation_.y(), orientation_.z();
  model::centerOfMass(*model_, data_, q_origin_);  // runs forwardKinematics
}

void KinematicsEstimator::reset(const SensorData& sensors, StanceSide stance) {
  requireEncoderJoints(sensors, joints_);
  alignment_count_ = 0;
  accel_sum_.setZero();
  previous_time_ = sensors.time;
  anchor_side_ = stance;
  update(sensors, stance);
}

const RobotState& KinematicsEstimator::update(const SensorData& sensors, StanceSide stance) {
  const double dt = sensors.time - previous_time_;
  previous_time_ = sensors.time;
  const bool placing = aligning();  // this sample is part of the alignment
  updateOrientation(sensors, dt);
  readJoints(sensors);
  computeKinematics();

  const Eigen::Vector3d stance_offset = model::framePosition(data_, foot_frame_[static_cast<std::size_t>(index(stance))]);
  if (placing) {
    // World frame: origin under the base at initial_base_xy, stance foot on the ground.
    anchor_position_ << params_.initial_base_xy + stance_offset.head<2>(), params_.ground_height;
    anchor_side_ = stance;
  } else if (stance != anchor_side_) {
    // Contact switch: the base from the old anchor, then the new foot's
    // current estimated world position becomes the anchor.
    const Eigen::Vector3d old_offset = model::framePosition(data_, foot_frame_[static_cast<std::size_t>(index(anchor_side_))]);
    anchor_position_ += stance_offset - old_offset;
    anchor_side_ = stance;
  }
  writeState(sensors.time, stance, previous_gyro_body_);
  return state_;
}

void KinematicsEstimator::writeState(double time, StanceSide stance, const Eigen::Vector3d& gyro_body) {
  const int frame = foot_frame_[static_cast<std::size_t>(index(stance))];
  const Eigen::Vector3d base = anchor_position_ - model::framePosition(data_, frame);
  const Eigen::Vector3d omega_world = orientation_ * gyro_body;

  // The foot point Jacobian is translation-invariant, so the FK at the origin serves.
  model::pointJacobian(*model_, data_, frame, Eigen::Vector3d::Zero(), foot_jacobian_);
  // Fixed-size blocks: a dynamic-row block product would allocate its temporary.
  Eigen::Vector3d base_velocity = -(foot_jacobian_.block<3, 3>(0, 3) * omega_world);
  base_velocity.noalias() -= foot_jacobian_.rightCols(model_->nj) * qdot_joints_;

  state_.time = time;
  state_.stance = stance;
  state_.q = q_origin_;
  state_.q.head<3>() = base;
  state_.v.head<3>() = base_velocity;
  state_.v.segment<3>(3) = omega_world;
  state_.v.tail(model_->nj) = qdot_joints_;
  state_.com_position = base;
  state_.com_velocity = base_velocity;
  state_.model_com = base + data_.com;
  state_.kinematic_base_position = base;
  state_.kinematic_base_velocity = base_velocity;
  state_.mocap_capture_time = -1.0;
  state_.mocap_leds_fused = 0;
}

}  // namespace pab::estimation
