#include "estimation/base_kalman_filter.hpp"

namespace pab::estimation {

void BaseKalmanFilter::reset(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                             double position_variance, double velocity_variance) {
  state_.row(0) = position.transpose();
  state_.row(1) = velocity.transpose();
  covariance_ << position_variance, 0.0, 0.0, velocity_variance;
}

Eigen::Matrix2d BaseKalmanFilter::transition(double dt) {
  Eigen::Matrix2d F;
  F << 1.0, dt, 0.0, 1.0;
  return F;
}

Eigen::Matrix2d BaseKalmanFilter::processNoise(double q, double dt) {
  Eigen::Matrix2d Q;
  Q << dt * dt * dt / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt;
  return q * Q;
}

void BaseKalmanFilter::predict(double dt, const Eigen::Vector3d& acceleration) {
  if (dt == 0.0) return;
  const Eigen::Matrix2d F = transition(dt);
  state_ = F * state_;
  state_.row(0) += (0.5 * dt * dt) * acceleration.transpose();
  state_.row(1) += dt * acceleration.transpose();
  covariance_ = F * covariance_ * F.transpose() + processNoise(acceleration_psd_, dt);
}

void BaseKalmanFilter::update(int row, const Eigen::Vector3d& measured, double variance) {
  // H selects one state row: S = P(row,row) + r, K = P H^T / S.
  const double innovation_variance = covariance_(row, row) + variance;
  const Eigen::Vector2d gain = covariance_.col(row) / innovation_variance;
  const Eigen::RowVector3d innovation = measured.transpose() - state_.row(row);
  state_.noalias() += gain * innovation;
  // Joseph form: P = (I - K H) P (I - K H)^T + K r K^T.
  Eigen::Matrix2d I_KH = Eigen::Matrix2d::Identity();
  I_KH.col(row) -= gain;
  covariance_ = I_KH * covariance_ * I_KH.transpose() + variance * gain * gain.transpose();
}

}  // namespace pab::estimation
