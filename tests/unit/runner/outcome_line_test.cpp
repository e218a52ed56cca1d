// The terminal's outcome line, from hand-made metrics: counts from the
// survival rate, the fall steps as one step or a range, the time for one seed
// only, nothing when the metrics do not say.
#include <gtest/gtest.h>

#include <limits>

#include "backend.hpp"
#include "run_experiment.hpp"

namespace {

using pab::runner::Metrics;
using pab::runner::outcomeLine;

Metrics metrics(std::initializer_list<std::pair<const char*, double>> values) {
  Metrics m;
  for (const auto& [name, value] : values) m.set(name, value);
  return m;
}

TEST(OutcomeLine, SaysHowTheSeedsEnded) {
  EXPECT_EQ(outcomeLine(metrics({{"seeds_run", 20}, {"survival_rate", 1.0}})),
            "outcome: every seed (20) completed its steps");
  EXPECT_EQ(outcomeLine(metrics({{"seeds_run", 20}, {"survival_rate", 0.7}, {"min_fall_step", 12},
                                 {"max_fall_step", 166}, {"first_fall_time", 9.1}})),
            "outcome: 6 of 20 seeds did not complete their steps, falling at steps 12-166");
  EXPECT_EQ(outcomeLine(metrics({{"seeds_run", 1}, {"survival_rate", 0.0}, {"min_fall_step", 4},
                                 {"max_fall_step", 4}, {"first_fall_time", 5.97867}})),
            "outcome: 1 of 1 seeds did not complete their steps, falling at step 4 (t = 5.97867 s)");
  // Stopped without a fall (no fall steps): the count alone (the LIP backend too).
  EXPECT_EQ(outcomeLine(metrics({{"seeds_run", 3}, {"survival_rate", 2.0 / 3.0}, {"min_fall_step", -1},
                                 {"max_fall_step", -1}})),
            "outcome: 1 of 3 seeds did not complete their steps");
}

TEST(OutcomeLine, EmptyWhenTheMetricsDoNotSay) {
  EXPECT_EQ(outcomeLine(metrics({})), "");
  EXPECT_EQ(outcomeLine(metrics({{"seeds_run", 0}, {"survival_rate", 0.0}})), "");
  EXPECT_EQ(outcomeLine(metrics({{"seeds_run", 2}, {"survival_rate", std::numeric_limits<double>::quiet_NaN()}})), "");
}

}  // namespace
