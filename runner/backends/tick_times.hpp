#pragma once
// The control tick's durations over a run, in a buffer that never grows once
// made, so recording them allocates nothing inside the control loop. A run
// has as many ticks as the robot sends packets, which its clock, not the
// robot file's control rate, decides; so a run longer than `capacity` ticks
// keeps every 2nd of the samples so far and from then on records every 2nd
// tick (every 4th after the next fill, ...). The median and the 99th
// percentile then come from evenly spaced ticks of the whole run.

#include <cstddef>
#include <vector>

namespace pab::runner {

class TickTimes {
 public:
  explicit TickTimes(std::size_t capacity) { samples_.reserve(capacity < 2 ? 2 : capacity); }

  void add(double us) {
    if (ticks_++ % stride_ != 0) return;
    if (samples_.size() == samples_.capacity()) {
      std::size_t kept = 0;
      for (std::size_t i = 0; i < samples_.size(); i += 2) samples_[kept++] = samples_[i];
      samples_.resize(kept);
      stride_ *= 2;
      if ((ticks_ - 1) % stride_ != 0) return;
    }
    samples_.push_back(us);
  }

  const std::vector<double>& samples() const { return samples_; }
  std::size_t ticks() const { return ticks_; }

 private:
  std::vector<double> samples_;
  std::size_t stride_ = 1;  // record every stride_-th tick
  std::size_t ticks_ = 0;   // ticks seen
};

}  // namespace pab::runner
