#pragma once
// The base Kalman filter with a short history, so MoCap packets that arrive
// late are fused at the time they were captured (out-of-sequence measurement
// by re-filtering, Bar-Shalom, "Update with out-of-sequence measurements in
// tracking: exact solution", 2002, the "reprocessing" baseline).
//
// Every control tick advance() predicts to the tick with the measured
// acceleration, fuses the kinematic velocity and records the tick (its inputs,
// its base orientation and the filter after it). A packet captured at t_c is fused at the recorded tick j
// nearest to t_c, and the ticks after j are re-filtered from their recorded
// inputs. Exact when t_c falls on a tick (a delayed packet then gives the same
// estimate as an undelayed one, to rounding). Otherwise the LED position is
// shifted to t_j with the filter's velocity at j, z + v_j (t_j - t_c):
// |t_j - t_c| <= half a tick (0.33 ms at 1500 Hz), so the residual is
// a |t_j - t_c|^2 / 2 < 1e-6 m for a base acceleration a < 10 m/s^2.
//
// The history is a ring of fixed capacity allocated at construction: no
// allocation per tick.

#include <Eigen/Core>

#include <span>
#include <vector>

#include "estimation/base_kalman_filter.hpp"

namespace pab::estimation {

struct PositionMeasurement {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] world, of the base origin
  double variance = 0.0;                               // [m^2] per axis
};

class DelayedBaseFilter {
 public:
  struct Tick {
    double time = 0.0;                                   // [s]
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // [m/s^2] world, over the interval ending here
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // [m/s] fused velocity measurement
    double velocity_variance = 0.0;                      // [m^2/s^2]; 0: none fused
    Eigen::Matrix3d base_rotation = Eigen::Matrix3d::Identity();  // maps LEDs captured at this tick
    BaseKalmanFilter filter;                             // after everything fused at this tick
  };

  DelayedBaseFilter(double acceleration_psd, int history_ticks);

  // Starts the history with one tick at `time`.
  void reset(double time, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
             double position_variance, double velocity_variance, const Eigen::Matrix3d& base_rotation);
  // Predicts to `time` (after the newest tick) with `acceleration`, fuses the
  // velocity measurement (skipped when velocity_variance <= 0) and records the tick.
  void advance(double time, const Eigen::Vector3d& acceleration, const Eigen::Vector3d& velocity,
               double velocity_variance, const Eigen::Matrix3d& base_rotation);

  // The recorded tick nearest to `capture_time` (the newest for a stamp after
  // it); nullptr when the stamp is before the oldest recorded tick.
  const Tick* tickFor(double capture_time) const;
  // Fuses base positions captured at `capture_time` at tickFor(capture_time)
  // and re-filters the ticks after it. False (and nothing changes) when the
  // capture is older than the history.
  bool correct(double capture_time, std::span<const PositionMeasurement> measurements);

  const BaseKalmanFilter& current() const { return newest().filter; }
  const Tick& newest() const { return ticks_[slot(count_ - 1)]; }
  int size() const { return count_; }
  int capacity() const { return static_cast<int>(ticks_.size()); }

 private:
  // Ring index of the age-ordered position i (0 = oldest).
  std::size_t slot(int i) const { return (head_ + static_cast<std::size_t>(i)) % ticks_.size(); }
  int indexFor(double capture_time) const;

  std::vector<Tick> ticks_;
  std::size_t head_ = 0;  // oldest
  int count_ = 0;
};

}  // namespace pab::estimation
