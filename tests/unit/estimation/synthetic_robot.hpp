#pragma once
// Synthetic Mercury sensor streams for the estimator tests: a prescribed base
// pose (closed form), the stance foot (or both feet) held at fixed world
// points by leg inverse kinematics (Newton on the model's point Jacobian, to
// 1e-14 m), joint rates by central differences of that IK, and the exact
// body-frame gyro. The reference the estimators are checked against is the
// prescribed pose, not anything the estimators compute.

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/signals.hpp"
#include "model/jacobians.hpp"
#include "model/kinematics.hpp"
#include "model/urdf_loader.hpp"

namespace pab::estimation::testing {

inline const std::vector<std::string>& mercuryActuatedJoints() {
  static const std::vector<std::string> names{"r_abduction", "r_hip", "r_knee",
                                              "l_abduction", "l_hip", "l_knee"};
  return names;
}

inline model::Model loadMercury() {
  model::ModelOptions options;
  options.jointOrder = mercuryActuatedJoints();
  return model::loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf", options);
}

struct BasePose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // [m] world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();    // [m/s] world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // base to world
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();   // [rad/s] base frame
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // [m/s^2] world, of the base origin
};
using PoseFunction = std::function<BasePose(double)>;

// Base swaying (sinusoids per axis) and turning at a constant body rate from a
// tilted start: the gyro is exactly integrable, so the kinematics estimator
// must reproduce it to rounding.
inline BasePose swayPose(double t) {
  const double w = 2.0 * M_PI;
  const Eigen::Vector3d amplitude(0.01, 0.03, 0.008), frequency(1.5, 1.0, 2.0);
  BasePose pose;
  pose.position = Eigen::Vector3d(0.1, -0.05, 0.9);
  for (int i = 0; i < 3; ++i) {
    const double f = w * frequency[i];
    pose.position[i] += amplitude[i] * std::sin(f * t);
    pose.velocity[i] = amplitude[i] * f * std::cos(f * t);
    pose.acceleration[i] = -amplitude[i] * f * f * std::sin(f * t);
  }
  pose.body_rate = Eigen::Vector3d(0.1, -0.05, 0.08);
  const Eigen::Matrix3d start = (Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())).toRotationMatrix();
  pose.rotation = start * Eigen::AngleAxisd(pose.body_rate.norm() * t, pose.body_rate.normalized()).toRotationMatrix();
  return pose;
}

// Generates SensorData and GroundTruth for a pose function with the feet in
// `fixed_feet` (indices 0 right, 1 left) held where they are at t = 0; a free
// leg follows a smooth joint-space swing.
class SyntheticRobot {
 public:
  SyntheticRobot(PoseFunction pose, std::vector<int> fixed_feet)
      : model_(loadMercury()), data_(model_), pose_(std::move(pose)), fixed_(std::move(fixed_feet)) {
    feet_ = {model_.frameIndex("r_foot"), model_.frameIndex("l_foot")};
    q_ = Eigen::VectorXd::Zero(model_.nq);
    setBase(q_, pose_(0.0));
    q_.tail(6) << 0.0, -0.3, 0.6, 0.0, -0.3, 0.6;  // bent-knee stance
    model::forwardKinematics(model_, data_, q_);
    for (int side = 0; side < 2; ++side) anchors_[side] = model::framePosition(data_, feet_[side]);
  }

  const model::Model& model() const { return model_; }

  // The accelerometer reads the IMU point's specific force. False: the base
  // origin's, for tests whose gravity alignment must be exact on a base that
  // turns from t = 0 (swayPose's 0.14 rad/s puts 4 mm/s^2 of centripetal
  // acceleration at the IMU, 0.4 mrad of tilt for an alignment that assumes
  // a still robot).
  bool imu_lever_arm = true;
  const Eigen::Vector3d& footAnchor(int side) const { return anchors_[side]; }

  // q at time t: base from the pose, fixed legs by IK (warm-started), free legs swinging.
  Eigen::VectorXd configuration(double t) {
    setBase(q_, pose_(t));
    for (int side = 0; side < 2; ++side) {
      if (isFixed(side)) solveLeg(q_, side);
      else q_.segment<3>(7 + 3 * side) = swingJoints(t);
    }
    return q_;
  }

  // Sensors (exact unless the caller corrupts them) and truth at time t.
  void sample(double t, SensorData& sensors, GroundTruth& truth) {
    const double h = 1e-5;  // [s] central difference of the IK: error ~h^2 |q'''| ~ 1e-10 rad/s
    const Eigen::VectorXd q_minus = configuration(t - h);
    const Eigen::VectorXd q_plus = configuration(t + h);
    const Eigen::VectorXd q = configuration(t);
    const BasePose pose = pose_(t);
    sensors.resize(6, 0);
    sensors.time = t;
    sensors.motor_position = q.tail(6);
    sensors.motor_velocity = (q_plus.tail(6) - q_minus.tail(6)) / (2.0 * h);
    sensors.joint_position = sensors.motor_position;
    sensors.imu.angular_velocity = pose.body_rate;  // IMU frame = base rotation-wise (URDF)
    // Specific force at the IMU point (the MoCap fusion predicts with it):
    // the base's acceleration plus the lever arm's, alpha x r + w x (w x r),
    // in world, with the body rate's derivative by the same central difference.
    const model::Frame& imu = model_.frames[static_cast<std::size_t>(model_.frameIndex("imu"))];
    const Eigen::Vector3d r = pose.rotation * imu.placementInBody.translation;
    const Eigen::Vector3d w = pose.rotation * pose.body_rate;
    const Eigen::Vector3d alpha = pose.rotation * (pose_(t + h).body_rate - pose_(t - h).body_rate) / (2.0 * h);
    const Eigen::Vector3d imu_acceleration =
        pose.acceleration + (imu_lever_arm ? Eigen::Vector3d(alpha.cross(r) + w.cross(w.cross(r))) : Eigen::Vector3d::Zero());
    sensors.imu.linear_acceleration =
        (pose.rotation * imu.placementInBody.rotation).transpose() * (imu_acceleration - model_.gravity);
    for (int side = 0; side < 2; ++side) sensors.foot_contact[static_cast<std::size_t>(side)] = isFixed(side);
    truth.resize(6);
    truth.q = q;
    truth.v.head<3>() = pose.velocity;
    truth.v.segment<3>(3) = pose.rotation * pose.body_rate;
    truth.v.tail(6) = sensors.motor_velocity;
  }

 private:
  static void setBase(Eigen::VectorXd& q, const BasePose& pose) {
    const Eigen::Quaterniond quat(pose.rotation);
    q.head<3>() = pose.position;
    q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  }
  bool isFixed(int side) const {
    for (int f : fixed_) if (f == side) return true;
    return false;
  }
  static Eigen::Vector3d swingJoints(double t) {
    return {0.05 * std::sin(3.0 * t), -0.3 + 0.2 * std::sin(4.0 * t), 0.6 + 0.1 * std::sin(5.0 * t)};
  }
  void solveLeg(Eigen::VectorXd& q, int side) {
    Eigen::MatrixXd J(3, model_.nv);
    for (int iteration = 0; iteration < 50; ++iteration) {
      model::forwardKinematics(model_, data_, q);
      const Eigen::Vector3d error = anchors_[side] - model::framePosition(data_, feet_[side]);
      if (error.norm() < 1e-14) return;
      model::pointJacobian(model_, data_, feet_[side], Eigen::Vector3d::Zero(), J);
      const Eigen::Matrix3d leg = J.middleCols<3>(6 + 3 * side);
      q.segment<3>(7 + 3 * side) += leg.partialPivLu().solve(error);
    }
  }

  model::Model model_;
  model::Data data_;
  PoseFunction pose_;
  std::vector<int> fixed_;
  std::array<int, 2> feet_{};
  std::array<Eigen::Vector3d, 2> anchors_;
  Eigen::VectorXd q_;
};

}  // namespace pab::estimation::testing
