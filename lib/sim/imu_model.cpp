#include "sim/imu_model.hpp"

#include <cmath>

namespace pab::sim {

ImuModel::ImuModel(const ImuParams& params, double sample_period, std::uint64_t seed)
    : noise_(seed, kImuStream),
      gyro_sigma_(params.gyro_noise_density / std::sqrt(sample_period)),
      accel_sigma_(params.accel_noise_density / std::sqrt(sample_period)),
      gyro_walk_step_(params.gyro_bias_walk * std::sqrt(sample_period)),
      accel_walk_step_(params.accel_bias_walk * std::sqrt(sample_period)) {
  for (int axis = 0; axis < 3; ++axis) gyro_bias_(axis) = noise_(params.gyro_bias_sigma);
  for (int axis = 0; axis < 3; ++axis) accel_bias_(axis) = noise_(params.accel_bias_sigma);
}

ImuReading ImuModel::sample(const Eigen::Vector3d& angular_velocity,
                            const Eigen::Vector3d& specific_force) {
  ImuReading out;
  for (int axis = 0; axis < 3; ++axis) {
    out.angular_velocity(axis) = angular_velocity(axis) + gyro_bias_(axis) + noise_(gyro_sigma_);
    out.specific_force(axis) = specific_force(axis) + accel_bias_(axis) + noise_(accel_sigma_);
  }
  for (int axis = 0; axis < 3; ++axis) gyro_bias_(axis) += noise_(gyro_walk_step_);
  for (int axis = 0; axis < 3; ++axis) accel_bias_(axis) += noise_(accel_walk_step_);
  return out;
}

}  // namespace pab::sim
