#include "estimation/delayed_base_filter.hpp"

#include <cmath>
#include <stdexcept>

namespace pab::estimation {

DelayedBaseFilter::DelayedBaseFilter(double acceleration_psd, int history_ticks) {
  if (history_ticks < 1) throw std::invalid_argument("DelayedBaseFilter: history_ticks must be >= 1");
  Tick blank;
  blank.filter = BaseKalmanFilter(acceleration_psd);
  ticks_.assign(static_cast<std::size_t>(history_ticks), blank);
}

void DelayedBaseFilter::reset(double time, const Eigen::Vector3d& position,
                              const Eigen::Vector3d& velocity, double position_variance,
                              double velocity_variance, const Eigen::Matrix3d& base_rotation) {
  head_ = 0;
  count_ = 1;
  Tick& tick = ticks_[0];
  tick.time = time;
  tick.acceleration.setZero();
  tick.velocity.setZero();
  tick.velocity_variance = 0.0;
  tick.base_rotation = base_rotation;
  tick.filter.reset(position, velocity, position_variance, velocity_variance);
}

void DelayedBaseFilter::advance(double time, const Eigen::Vector3d& acceleration,
                                const Eigen::Vector3d& velocity, double velocity_variance,
                                const Eigen::Matrix3d& base_rotation) {
  const Tick& previous = newest();
  BaseKalmanFilter filter = previous.filter;
  filter.predict(time - previous.time, acceleration);
  if (velocity_variance > 0.0) filter.updateVelocity(velocity, velocity_variance);

  if (count_ < capacity()) {
    ++count_;
  } else {
    head_ = (head_ + 1) % ticks_.size();  // drop the oldest
  }
  Tick& tick = ticks_[slot(count_ - 1)];
  tick.time = time;
  tick.acceleration = acceleration;
  tick.velocity = velocity;
  tick.velocity_variance = velocity_variance;
  tick.base_rotation = base_rotation;
  tick.filter = filter;
}

int DelayedBaseFilter::indexFor(double capture_time) const {
  if (count_ == 0 || capture_time < ticks_[slot(0)].time) return -1;
  // Newest first: packets are at most a few ticks old.
  for (int i = count_ - 1; i >= 0; --i) {
    const double t = ticks_[slot(i)].time;
    if (t <= capture_time) {
      if (i + 1 < count_) {
        const double next = ticks_[slot(i + 1)].time;
        if (next - capture_time < capture_time - t) return i + 1;
      }
      return i;
    }
  }
  return -1;
}

const DelayedBaseFilter::Tick* DelayedBaseFilter::tickFor(double capture_time) const {
  const int i = indexFor(capture_time);
  return i < 0 ? nullptr : &ticks_[slot(i)];
}

bool DelayedBaseFilter::correct(double capture_time, std::span<const PositionMeasurement> measurements) {
  const int j = indexFor(capture_time);
  if (j < 0) return false;
  Tick& at = ticks_[slot(j)];
  // Shift the positions from t_c to t_j along the estimated velocity (header).
  const Eigen::Vector3d shift = at.filter.velocity() * (at.time - capture_time);
  for (const PositionMeasurement& m : measurements)
    at.filter.updatePosition(m.position + shift, m.variance);

  for (int i = j + 1; i < count_; ++i) {
    const Tick& before = ticks_[slot(i - 1)];
    Tick& tick = ticks_[slot(i)];
    tick.filter = before.filter;
    tick.filter.predict(tick.time - before.time, tick.acceleration);
    if (tick.velocity_variance > 0.0) tick.filter.updateVelocity(tick.velocity, tick.velocity_variance);
  }
  return true;
}

}  // namespace pab::estimation
