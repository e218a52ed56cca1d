// Interrupt handling of the commands (runner/interrupt_scope.hpp): a SIGINT,
// SIGTERM or SIGHUP inside an InterruptScope sets the flag instead of ending
// the process, and scopes nest, so a sweep's interrupt between two points
// survives the next point's run opening its own scope.
#include <gtest/gtest.h>

#include <csignal>
#include <utility>

#include "run_experiment.hpp"

namespace pab::runner {
namespace {

TEST(InterruptScope, SigintSetsTheFlagAndNestedScopesKeepIt) {
  {
    InterruptScope sweep;
    EXPECT_FALSE(interruptFlag().load());
    ASSERT_EQ(std::raise(SIGINT), 0);  // would end the test binary without the handler
    EXPECT_TRUE(interruptFlag().load());
    {
      InterruptScope point;  // the next point's run
      EXPECT_TRUE(interruptFlag().load()) << "an inner scope cleared the outer one's interrupt";
    }
    ASSERT_EQ(std::raise(SIGINT), 0);  // the inner scope left the handler in place
    EXPECT_TRUE(interruptFlag().load());
  }
  // Outside every scope the previous disposition is back; a new scope starts clear.
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
  InterruptScope fresh;
  EXPECT_FALSE(interruptFlag().load());
}

// kill's and timeout's SIGTERM and a closed terminal's SIGHUP stop a run as
// Ctrl-C does (they ended the process before, leaving run.json "running").
TEST(InterruptScope, SigtermAndSighupSetTheFlagAndAreNamed) {
  for (const auto& [signal, name] : {std::pair{SIGTERM, "SIGTERM"}, std::pair{SIGHUP, "SIGHUP"},
                                     std::pair{SIGINT, "SIGINT"}}) {
    {
      InterruptScope scope;
      EXPECT_FALSE(interruptFlag().load()) << name;
      EXPECT_EQ(interruptSignalName(), "interrupt") << name;  // none yet
      EXPECT_EQ(interruptSignal(), SIGINT) << name;
      ASSERT_EQ(std::raise(signal), 0) << name;  // would end the test binary without the handler
      EXPECT_TRUE(interruptFlag().load()) << name;
      EXPECT_EQ(interruptSignalName(), name);
      EXPECT_EQ(interruptSignal(), signal);  // what a sweep passes on to its points
    }
    struct sigaction now {};
    sigaction(signal, nullptr, &now);
    EXPECT_EQ(now.sa_handler, SIG_DFL) << name;  // restored
  }
}

}  // namespace
}  // namespace pab::runner
