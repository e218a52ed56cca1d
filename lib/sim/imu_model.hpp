#pragma once
// IMU error model: reading = truth + bias + white noise, per axis, with the
// bias drawn at turn-on and then random-walking. White noise of density
// D (unit/sqrt(Hz)) sampled every dt has per-sample sigma D / sqrt(dt).

#include <Eigen/Core>
#include <cstdint>

#include "sim/random_stream.hpp"
#include "sim/sim_params.hpp"

namespace pab::sim {

struct ImuReading {
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, IMU frame
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();    // m/s^2, IMU frame (a - g)
};

class ImuModel {
 public:
  ImuModel(const ImuParams& params, double sample_period, std::uint64_t seed);

  // One sample from the true angular velocity and specific force (IMU frame).
  ImuReading sample(const Eigen::Vector3d& angular_velocity, const Eigen::Vector3d& specific_force);

  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }
  const Eigen::Vector3d& accelBias() const { return accel_bias_; }
  double gyroSampleSigma() const { return gyro_sigma_; }    // rad/s per sample
  double accelSampleSigma() const { return accel_sigma_; }  // m/s^2 per sample

 private:
  NormalStream noise_;
  double gyro_sigma_, accel_sigma_;          // white noise per sample
  double gyro_walk_step_, accel_walk_step_;  // bias walk per sample
  Eigen::Vector3d gyro_bias_, accel_bias_;
};

}  // namespace pab::sim
