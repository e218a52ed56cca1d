#pragma once
// Kalman filter of the base translation: per world axis, state [position;
// velocity] with white-noise acceleration (the discretised continuous
// white-noise-acceleration model, Bar-Shalom, "Estimation with Applications
// to Tracking and Navigation", 6.2.2):
//   x_{k+1} = F x_k + w,  F = [1 dt; 0 1],  Q = q [dt^3/3 dt^2/2; dt^2/2 dt].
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

  // q: acceleration spectral density [m^2/s^3].
  explicit BaseKalmanFilter(double acceleration_psd = 0.0) : acceleration_psd_(acceleration_psd) {}

  void reset(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
             double position_variance, double velocity_variance);
  void predict(double dt);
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
