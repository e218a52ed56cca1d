#include "interrupt_scope.hpp"

#include <cstring>

namespace pab::runner {

std::atomic<bool>& interruptFlag() {
  static std::atomic<bool> flag{false};
  return flag;
}

namespace {

std::atomic<int> last_signal{0};  // lock-free on every target PAB builds for
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler stores it");

extern "C" void onInterrupt(int signal) {
  last_signal.store(signal);
  interruptFlag().store(true);
}

int interrupt_scope_depth = 0;  // the commands are single-threaded; a fork inherits it

}  // namespace

int interruptSignal() {
  const int signal = last_signal.load();
  return signal > 0 ? signal : SIGINT;
}

std::string interruptSignalName() {
  const int signal = last_signal.load();
  const char* name = signal > 0 ? ::sigabbrev_np(signal) : nullptr;
  return name ? std::string("SIG") + name : std::string("interrupt");
}

InterruptScope::InterruptScope() : outermost_(interrupt_scope_depth++ == 0) {
  if (!outermost_) return;
  interruptFlag().store(false);
  last_signal.store(0);
  struct sigaction action {};
  action.sa_handler = &onInterrupt;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < kInterruptSignals.size(); ++i) sigaction(kInterruptSignals[i], &action, &previous_[i]);
}

InterruptScope::~InterruptScope() {
  --interrupt_scope_depth;
  if (!outermost_) return;
  for (std::size_t i = 0; i < kInterruptSignals.size(); ++i) sigaction(kInterruptSignals[i], &previous_[i], nullptr);
}

}  // namespace pab::runner
