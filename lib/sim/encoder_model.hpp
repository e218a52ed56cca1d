#pragma once
// Encoders count whole increments: the reading is the largest count not above
// the true angle, times the increment (floor, like a quadrature counter).

#include <cmath>
#include <numbers>

namespace pab::sim {

class Quantizer {
 public:
  explicit Quantizer(int counts_per_rev) : step_(2.0 * std::numbers::pi / counts_per_rev) {}
  double operator()(double angle) const { return step_ * std::floor(angle / step_); }
  double step() const { return step_; }  // rad per count

 private:
  double step_;
};

}  // namespace pab::sim
