#pragma once
// Motion capture of the robot's LEDs: a capture every packet period, each LED
// position with Gaussian noise, delivered after a fixed latency; an LED inside
// one of its occlusion windows is reported invisible (position NaN).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/random_stream.hpp"
#include "sim/sim_params.hpp"

namespace pab::sim {

struct MocapPacket {
  std::uint64_t sequence = 0;  // 1, 2, ... ; 0 = nothing delivered yet
  double capture_time = 0.0;   // s, when the LEDs were seen
  double arrival_time = 0.0;   // s, when the packet reached the robot
  Eigen::Matrix3Xd positions;  // m, world frame, one column per LED; NaN when occluded
  Eigen::Array<bool, Eigen::Dynamic, 1> visible;
};

class MocapModel {
 public:
  // `leds` are the LED names in column order. Throws std::invalid_argument when
  // an occlusion window names an LED that is not among them.
  MocapModel(const MocapParams& params, const std::vector<std::string>& leds, double time_step,
             std::uint64_t seed);

  // True when a capture is due at `time` (call captureAt then).
  bool captureDue(double time) const { return time >= next_capture_ - tolerance_; }
  // Records a capture at `time` of the LEDs at `true_positions` (3 x n, world).
  void captureAt(double time, const Eigen::Matrix3Xd& true_positions);
  // Delivers every packet whose arrival time has come; true when `latest()` changed.
  bool deliver(double time);

  const MocapPacket& latest() const { return latest_; }
  bool occluded(int led, double time) const;
  int ledCount() const { return static_cast<int>(leds_.size()); }
  const std::vector<std::string>& ledNames() const { return leds_; }

 private:
  struct Window {
    int led;
    double start, end;
  };

  MocapParams params_;
  std::vector<std::string> leds_;
  std::vector<Window> windows_;
  NormalStream noise_;
  double tolerance_;  // half a sim step: schedules run on the sim clock
  double next_capture_ = 0.0;
  std::uint64_t captured_ = 0;
  std::vector<MocapPacket> in_flight_;  // ring buffer, oldest at head_
  std::size_t head_ = 0, count_ = 0;
  MocapPacket latest_;
};

}  // namespace pab::sim
