#include "sim/mocap_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pab::sim {

MocapModel::MocapModel(const MocapParams& params, const std::vector<std::string>& leds,
                       double time_step, std::uint64_t seed)
    : params_(params), leds_(leds), noise_(seed, kMocapStream), tolerance_(0.5 * time_step) {
  for (const OcclusionWindow& window : params.occlusions) {
    int index = -1;
    for (std::size_t i = 0; i < leds.size(); ++i)
      if (leds[i] == window.led) index = static_cast<int>(i);
    if (index < 0)
      throw std::invalid_argument("sim.mocap.occlusions names LED '" + window.led +
                                  "', which is not one of the robot's LED frames");
    windows_.push_back(Window{index, window.start, window.start + window.duration});
  }
  // Packets in flight at once: latency / period, plus the one being captured.
  const auto capacity = static_cast<std::size_t>(std::ceil(params.latency / params.packet_period)) + 2;
  MocapPacket blank;
  blank.positions = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(leds.size()));
  blank.visible = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(static_cast<Eigen::Index>(leds.size()), false);
  in_flight_.assign(capacity, blank);
  latest_ = blank;
}

bool MocapModel::occluded(int led, double time) const {
  for (const Window& window : windows_)
    if (window.led == led && time >= window.start && time < window.end) return true;
  return false;
}

void MocapModel::captureAt(double time, const Eigen::Matrix3Xd& true_positions) {
  if (count_ == in_flight_.size()) {  // cannot happen with the capacity above; drop the oldest
    head_ = (head_ + 1) % in_flight_.size();
    --count_;
  }
  MocapPacket& packet = in_flight_[(head_ + count_) % in_flight_.size()];
  ++count_;
  packet.sequence = ++captured_;
  packet.capture_time = time;
  packet.arrival_time = time + params_.latency;
  for (Eigen::Index led = 0; led < packet.positions.cols(); ++led) {
    const bool hidden = occluded(static_cast<int>(led), time);
    packet.visible(led) = !hidden;
    for (int axis = 0; axis < 3; ++axis) {
      const double noise = noise_(params_.noise_sigma);  // drawn even when hidden: streams stay aligned
      packet.positions(axis, led) =
          hidden ? std::numeric_limits<double>::quiet_NaN() : true_positions(axis, led) + noise;
    }
  }
  // Next capture on the fixed schedule k * period (never drifting with the sim step).
  next_capture_ = static_cast<double>(captured_) * params_.packet_period;
}

bool MocapModel::deliver(double time) {
  bool delivered = false;
  while (count_ > 0 && time >= in_flight_[head_].arrival_time - tolerance_) {
    latest_ = in_flight_[head_];
    head_ = (head_ + 1) % in_flight_.size();
    --count_;
    delivered = true;
  }
  return delivered;
}

}  // namespace pab::sim
