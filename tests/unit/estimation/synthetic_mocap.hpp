#pragma once
// A MoCap stream for the synthetic robot: the body LEDs (URDF frames) of the
// true configuration, captured every `packet_ticks` ticks with Gaussian noise
// and delivered `latency_ticks` later, as SensorData::leds + mocap_time.

#include <deque>
#include <functional>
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

  // Where LED `index` is for the true q; default: lib/model's forward
  // kinematics (the estimator's own), or another library's (MuJoCo in a test
  // whose reference must not share the estimator's kinematics).
  using LedSource = std::function<Eigen::Vector3d(const Eigen::VectorXd& q, std::size_t index)>;
  void setLedSource(LedSource source) { source_ = std::move(source); }

  // Captures at tick k (if due) from the true q, then writes the newest
  // delivered packet into `sensors` (unchanged stamp when nothing new).
  void step(int tick, double time, const Eigen::VectorXd& q_true, SensorData& sensors) {
    if (tick % packet_ticks_ == 0) {
      model::forwardKinematics(model_, data_, q_true);
      Packet packet{tick + latency_ticks_, time, {}};
      for (std::size_t i = 0; i < frames_.size(); ++i) {
        const Eigen::Vector3d noise(sigma_ * normal_(rng_), sigma_ * normal_(rng_), sigma_ * normal_(rng_));
        const Eigen::Vector3d led = source_ ? source_(q_true, i) : Eigen::Vector3d(model::framePosition(data_, frames_[i]));
        packet.leds.push_back({led + noise, true});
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
  LedSource source_;
  double sigma_;
  int packet_ticks_, latency_ticks_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::deque<Packet> in_flight_;
  Packet latest_{};
  bool has_latest_ = false;
};

}  // namespace pab::estimation::testing
