#pragma once
// Deterministic Gaussian noise: one independent stream per sensor, all derived
// from the run's seed, so enabling one sensor never changes another's noise.
// std::mt19937_64's output is fixed by the standard, but std::normal_distribution
// (and the std::uniform_real_distribution of runner's releasePush) are
// implementation-defined: a seed means the same noise with one standard
// library (libstdc++ here), not across them. Kept as is: other draws would
// move every documented figure. (The LIP backend's runner/backends/
// seeded_errors.hpp converts the bits itself and is portable.)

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

// Stream identifiers; fixed forever so a seed keeps its noise (with one
// standard library, above).
enum SensorStream : std::uint64_t { kImuStream = 1, kMocapStream = 2, kReleasePushStream = 3 };

}  // namespace pab::sim
