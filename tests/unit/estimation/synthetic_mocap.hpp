#pragma once
// A MoCap stream for the synthetic robot: the body LEDs (URDF frames) of the
// true configuration, captured every `packet_ticks` ticks with Gaussian noise
// and delivered `latency_ticks` later, as SensorData::leds + mocap_time.

#include <deque>
#include <random>
#include <string>
#include <vector>

#include "common/signals.hpp"
#include "model/data.hpp"
#include "model/kinematics.hpp"

namespace pab::estimation::testing {

class SyntheticMocap {
 public:
  SyntheticMocap(const model::Model& model, std::vector<std::string> leds, double sigma,
                 int packet_ticks, int latency_ticks, unsigned seed)
      : model_(model), data_(model), sigma_(sigma), packet_ticks_(packet_ticks),
        latency_ticks_(latency_ticks), rng_(seed) {
    for (const std::string& led : leds) frames_.push_back(model.frameIndex(led));
  }

  // Captures at tick k (if due) from the true q, then writes the newest
  // delivered packet into `sensors` (unchanged stamp when nothing new).
  void step(int tick, double time, const Eigen::VectorXd& q_true, SensorData& sensors) {
    if (tick % packet_ticks_ == 0) {
      model::forwardKinematics(model_, data_, q_true);
      Packet packet{tick + latency_ticks_, time, {}};
      for (int frame : frames_) {
        const Eigen::Vector3d noise(sigma_ * normal_(rng_), sigma_ * normal_(rng_), sigma_ * normal_(rng_));
        packet.leds.push_back({model::framePosition(data_, frame) + noise, true});
      }
      in_flight_.push_back(packet);
    }
    while (!in_flight_.empty() && in_flight_.front().arrival_tick <= tick) {
      latest_ = in_flight_.front();
      in_flight_.pop_front();
      has_latest_ = true;
    }
    if (has_latest_) {
      sensors.leds = latest_.leds;
      sensors.mocap_time = latest_.capture_time;
    }
  }

 private:
  struct Packet {
    int arrival_tick;
    double capture_time;
    std::vector<LedReading> leds;
  };
  const model::Model& model_;
  model::Data data_;
  std::vector<int> frames_;
  double sigma_;
  int packet_ticks_, latency_ticks_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::deque<Packet> in_flight_;
  Packet latest_{};
  bool has_latest_ = false;
};

}  // namespace pab::estimation::testing
