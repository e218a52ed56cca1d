#pragma once
// Bounded, seeded error draws for the LIP experiments (paper Eq. 20). The
// generator is std::mt19937_64, whose output the standard fixes bit for bit;
// the conversion to doubles is written out here (std::uniform_real_distribution
// is implementation-defined), so a seed means the same errors everywhere.

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "experiment.hpp"

namespace pab::runner {

class SeededErrors {
 public:
  SeededErrors(std::uint64_t seed, const NoiseConfig& noise) : rng_(seed), noise_(noise) {}

  // Observation error (position, velocity) with |delta| <= delta_max.
  Eigen::Vector2d delta() {
    const double radius = noise_.distribution == ErrorDistribution::extreme
                              ? noise_.delta_max
                              : noise_.delta_max * std::sqrt(unit());  // uniform in the disc
    const double angle = 2.0 * std::numbers::pi * unit();
    return {radius * std::cos(angle), radius * std::sin(angle)};
  }

  // Landing error with |eta| <= eta_max.
  double eta() {
    if (noise_.distribution == ErrorDistribution::extreme)
      return (rng_() >> 63) ? noise_.eta_max : -noise_.eta_max;
    return noise_.eta_max * (2.0 * unit() - 1.0);
  }

 private:
  // [0, 1) from the top 53 bits.
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

  std::mt19937_64 rng_;
  NoiseConfig noise_;
};

}  // namespace pab::runner
