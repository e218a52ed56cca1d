#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace pab::runner {

Progress::Mode Progress::detect(bool quiet) {
  if (quiet) return Mode::quiet;
  return ::isatty(STDERR_FILENO) ? Mode::terminal : Mode::plain;
}

Progress::Progress(std::string label, Mode mode)
    : label_(std::move(label)), mode_(mode), start_(std::chrono::steady_clock::now()), last_print_(start_) {}

void Progress::update(std::uint64_t done, std::uint64_t total) {
  if (mode_ == Mode::quiet || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  const bool complete = done >= total;
  const auto since_print = now - last_print_;
  // Terminal: redraw at most 10 times a second. Plain: a line every 5 s.
  if (mode_ == Mode::terminal && since_print < std::chrono::milliseconds(100) && !complete) return;
  if (mode_ == Mode::plain && since_print < std::chrono::seconds(5) && !complete) return;
  if (mode_ == Mode::plain && complete && printed_ && since_print < std::chrono::milliseconds(1)) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (mode_ == Mode::terminal) {
    std::fprintf(stderr, "\r%s  %5.1f%%  %llu/%llu  elapsed %.1fs  ETA %.1fs\x1b[K", label_.c_str(),
                 100.0 * fraction, static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(total), elapsed, eta);
  } else {
    std::fprintf(stderr, "%s: %.1f%% (%llu/%llu), elapsed %.1f s, ETA %.1f s\n", label_.c_str(),
                 100.0 * fraction, static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(total), elapsed, eta);
  }
  printed_ = true;
}

void Progress::finish() {
  if (mode_ == Mode::terminal && printed_) std::fputc('\n', stderr);
  printed_ = false;
}

}  // namespace pab::runner
