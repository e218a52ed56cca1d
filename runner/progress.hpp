#pragma once
// Progress on stderr: a self-rewriting line with percentage and ETA when
// stderr is a terminal, a plain line at most every few seconds (and at 100%)
// when it is not (CI logs), nothing when quiet.

#include <chrono>
#include <cstdint>
#include <string>

namespace pab::runner {

class Progress {
 public:
  enum class Mode { terminal, plain, quiet };
  static Mode detect(bool quiet);  // quiet, or isatty(stderr)

  Progress(std::string label, Mode mode);
  void update(std::uint64_t done, std::uint64_t total);
  void finish();  // ends the terminal line

 private:
  std::string label_;
  Mode mode_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  bool printed_ = false;
};

}  // namespace pab::runner
