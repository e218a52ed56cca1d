#pragma once
// Kalman filter of a point's translation: per world axis, state [position;
// velocity] driven by a measured acceleration a (the accelerometer, as in
// Cheetah-Software's PositionVelocityEstimator) whose error is white (the
// discretised continuous white-noise-acceleration model, Bar-Shalom,
// "Estimation with Applications to Tracking and Navigation", 6.2.2):
//   x_{k+1} = F x_k + G a + w,  F = [1 dt; 0 1],  G = [dt^2/2; dt],
//   Q = q [dt^3/3 dt^2/2; dt^2/2 dt].
// With a = 0 it is the plain white-noise-acceleration tracker.
// Measurements are positions (z = p + n) or velocities (z = v + n) of all
// three axes at once with one isotropic variance, so the three axes share one
// 2 x 2 covariance and the filter costs a handful of flops per update.
// Updates use the Joseph form, which keeps P symmetric positive definite
// whatever the gain's rounding (as the authors' release did).

#include <Eigen/Core>

namespace pab::estimation {

class BaseKalmanFilter {
 public:
  using State = Eigen::Matrix<double, 2, 3>;  // rows (position, velocity), columns (x, y, z)

  // q: spectral density of the acceleration error [m^2/s^3]. Default 0: no
  // process noise; the estimator passes the robot file's
  // estimator.mocap.acceleration_psd (MocapFusionParams).
  explicit BaseKalmanFilter(double acceleration_psd = 0.0) : acceleration_psd_(acceleration_psd) {}

  void reset(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
             double position_variance, double velocity_variance);
  // acceleration: [m/s^2] world, held over the interval.
  void predict(double dt, const Eigen::Vector3d& acceleration = Eigen::Vector3d::Zero());
  void updatePosition(const Eigen::Vector3d& measured, double variance) { update(0, measured, variance); }
  void updateVelocity(const Eigen::Vector3d& measured, double variance) { update(1, measured, variance); }

  Eigen::Vector3d position() const { return state_.row(0).transpose(); }
  Eigen::Vector3d velocity() const { return state_.row(1).transpose(); }
  const State& state() const { return state_; }
  const Eigen::Matrix2d& covariance() const { return covariance_; }  // each axis, [m^2, m^2/s; ., m^2/s^2]
  double accelerationPsd() const { return acceleration_psd_; }

  static Eigen::Matrix2d transition(double dt);
  static Eigen::Matrix2d processNoise(double acceleration_psd, double dt);

 private:
  void update(int row, const Eigen::Vector3d& measured, double variance);

  double acceleration_psd_;
  State state_ = State::Zero();
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Identity();
};

}  // namespace pab::estimation
