#pragma once
// Deterministic Gaussian noise: one independent stream per sensor, all derived
// from the run's seed, so enabling one sensor never changes another's noise.

#include <cstdint>
#include <random>

namespace pab::sim {

// SplitMix64 of (seed, stream): decorrelated seeds for std::mt19937_64.
constexpr std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class NormalStream {
 public:
  NormalStream(std::uint64_t seed, std::uint64_t stream) : engine_(deriveSeed(seed, stream)) {}
  double operator()(double sigma) { return sigma * unit_(engine_); }

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

// Stream identifiers; fixed forever so a seed always means the same noise.
enum SensorStream : std::uint64_t { kImuStream = 1, kMocapStream = 2, kReleasePushStream = 3 };

}  // namespace pab::sim
