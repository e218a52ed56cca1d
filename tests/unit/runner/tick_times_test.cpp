// TickTimes: a run longer than its buffer keeps evenly spaced ticks, in the
// buffer it was given.
#include <gtest/gtest.h>

#include <vector>

#include "backends/tick_times.hpp"

namespace pab::runner {
namespace {

TEST(TickTimes, KeepsEvenlySpacedTicksWithoutGrowing) {
  TickTimes times(4);
  const double* buffer = times.samples().data();
  for (int tick = 0; tick < 13; ++tick) times.add(tick);
  EXPECT_EQ(times.samples(), (std::vector<double>{0.0, 4.0, 8.0, 12.0}));
  EXPECT_EQ(times.samples().data(), buffer);  // never reallocated
  EXPECT_EQ(times.samples().capacity(), 4u);
  EXPECT_EQ(times.ticks(), 13u);
}

TEST(TickTimes, KeepsEveryTickWhileThereIsRoom) {
  TickTimes times(8);
  for (int tick = 0; tick < 5; ++tick) times.add(10.0 * tick);
  EXPECT_EQ(times.samples(), (std::vector<double>{0.0, 10.0, 20.0, 30.0, 40.0}));
}

}  // namespace
}  // namespace pab::runner
