#pragma once
// How the commands stop on a signal: SIGINT (Ctrl-C), SIGTERM (kill,
// timeout's default, a harness or service manager) and SIGHUP (the terminal
// closed) each set one flag instead of ending the process, so the run stops
// after its current step and unwinds as usual: the logs are flushed,
// summary.json and run.json say "interrupted", and backend hardware says
// goodbye to the robot. Every command that takes the flag exits 130 then,
// whichever of the three it was (run.json's message names it).

#include <signal.h>

#include <array>
#include <atomic>
#include <string>

namespace pab::runner {

// The signals an InterruptScope takes.
inline constexpr std::array<int, 3> kInterruptSignals{SIGINT, SIGTERM, SIGHUP};

// Set by the handler that an InterruptScope installs.
std::atomic<bool>& interruptFlag();

// The signal that set the flag last, SIGINT when it was set without one
// (what a command passes on to the children it stops).
int interruptSignal();
// Its name ("SIGTERM"), or "interrupt" when the flag was set without one.
std::string interruptSignalName();

// Installs that handler for kInterruptSignals (and clears the flag) for its
// scope, then restores the previous dispositions. Scopes nest: only the
// outermost installs and clears, so a sweep's Ctrl-C between two points is
// not lost when the next point's run opens its own scope.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  bool outermost_ = false;
  std::array<struct sigaction, kInterruptSignals.size()> previous_{};
};

}  // namespace pab::runner
