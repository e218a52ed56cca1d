// Ctrl-C handling of the commands (runner/run_experiment.hpp): a SIGINT inside
// an InterruptScope sets the flag instead of ending the process, and scopes
// nest, so a sweep's interrupt between two points survives the next point's
// run opening its own scope.
#include <gtest/gtest.h>

#include <csignal>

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

}  // namespace
}  // namespace pab::runner
