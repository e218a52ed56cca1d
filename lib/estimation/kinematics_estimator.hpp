#pragma once
// Kinematics estimator (paper Sec. V-A, Fig. 6; facts "Estimation"), what
// Mercury computes from on-board sensing only:
//  - joints: the motor encoders through the transmission (SensorData::
//    motor_position is already joint-side); the SEA spring deflection is
//    ignored, as on the robot;
//  - orientation: tilt from the mean accelerometer over the first
//    alignment_samples ticks, then the gyro integrated with the mean of
//    consecutive samples (second order in dt);
//  - base position: the base is placed so that the stance foot frame sits at
//    its stored world position. When the stance changes, the new stance foot's
//    current estimated world position is stored, so the base is continuous
//    across the switch and all drift accumulates step by step, as on the robot;
//  - base velocity: from the stance-foot Jacobian with the foot at rest,
//    0 = J_foot v  =>  v_base = -(J_angular omega + J_joints qdot),
//    with the gyro rate and the encoder joint rates. Chosen over
//    differentiating the base position: it is the same kinematics without the
//    one-tick lag and 1/dt amplification of encoder quantisation, and it keeps
//    the fluctuation that comes from the kinematics itself (stance-foot roll on
//    the passive ankle, spring deflection, model error), which is what Fig. 6(b)
//    shows.
// The planner's CoM state is the base (RobotState::com_*, Sec. V-A).

#include <Eigen/Geometry>

#include <array>
#include <vector>

#include "estimation/encoder_joints.hpp"
#include "estimation/estimator.hpp"
#include "model/data.hpp"

namespace pab::estimation {

class KinematicsEstimator final : public Estimator {
 public:
  KinematicsEstimator(const model::Model& model, const KinematicsEstimatorParams& params);

  EstimatorMode mode() const override { return EstimatorMode::Kinematics; }
  void reset(const SensorData& sensors, StanceSide stance) override;
  const RobotState& update(const SensorData& sensors, StanceSide stance) override;
  const RobotState& state() const override { return state_; }

  // Stored world position of the anchored (stance) foot frame.
  const Eigen::Vector3d& anchorPosition() const { return anchor_position_; }
  const Eigen::Quaterniond& orientation() const { return orientation_; }
  bool aligning() const { return alignment_count_ < params_.alignment_samples; }
  const model::Model& model() const { return *model_; }

 private:
  void readJoints(const SensorData& sensors);
  void updateOrientation(const SensorData& sensors, double dt);
  // FK at the base origin; sets foot offsets and the model CoM offset.
  void computeKinematics();
  void writeState(double time, StanceSide stance, const Eigen::Vector3d& gyro_body);

  const model::Model* model_;
  KinematicsEstimatorParams params_;
  model::Data data_;
  std::vector<EncoderJoint> joints_;  // SensorData joint i -> model joint
  std::array<int, 2> foot_frame_{};   // right, left
  Eigen::Matrix3d imu_to_body_ = Eigen::Matrix3d::Identity();

  Eigen::VectorXd q_origin_;         // estimated q with the base at the world origin
  Eigen::VectorXd qdot_joints_;      // model joint rates
  Eigen::MatrixXd foot_jacobian_;    // 3 x nv
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d previous_gyro_body_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum_ = Eigen::Vector3d::Zero();
  int alignment_count_ = 0;
  double previous_time_ = 0.0;
  StanceSide anchor_side_ = StanceSide::Right;
  Eigen::Vector3d anchor_position_ = Eigen::Vector3d::Zero();
  RobotState state_;
};

}  // namespace pab::estimation
