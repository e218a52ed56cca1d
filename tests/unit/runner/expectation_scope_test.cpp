// requireStepsAfterSkip: the expectations it guards are those the schema
// flags after_skip, so a new one of that kind cannot be missed.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "backends/expectation_scope.hpp"

namespace {

using namespace pab::runner;

// Every expect: key, in schema order, with its after_skip flag.
struct AllExpectations {
  std::vector<std::pair<std::string, bool>> keys;
  template <class T>
  void field(const char* name, std::optional<T>&, const pab::config::FieldMeta& meta) {
    keys.emplace_back(name, meta.after_skip);
  }
};

// Sets the expectations `keys` (to their type's zero).
struct SetKeys {
  std::vector<std::string> keys;
  template <class T>
  void field(const char* name, std::optional<T>& value, const pab::config::FieldMeta&) {
    if (std::find(keys.begin(), keys.end(), name) != keys.end()) value = T{};
  }
};

std::vector<std::pair<std::string, bool>> allExpectations() {
  AllExpectations all;
  Expectations expect;
  expect.describe(all);
  return all.keys;
}

// Five steps and only the expectations `keys`.
Experiment fiveStepsExpecting(std::vector<std::string> keys) {
  Experiment e;
  e.steps = 5;
  SetKeys set{std::move(keys)};
  e.expect.describe(set);
  return e;
}

// requireStepsAfterSkip's message, "" when it accepts.
std::string skipError(const Experiment& e, int skip_steps) {
  try {
    requireStepsAfterSkip(e, {}, "sim.skip_steps", skip_steps);
  } catch (const pab::InputError& error) {
    return error.what();
  }
  return "";
}

TEST(StepsAfterSkip, TheStatisticsAfterTheSkipAreFlagged) {
  std::vector<std::string> flagged;
  for (const auto& [key, after_skip] : allExpectations())
    if (after_skip) flagged.push_back(key);
  for (const char* key : {"max_lateral_velocity", "max_typical_window_lateral_velocity", "max_lateral_position",
                          "max_step", "min_median_landing_error", "max_median_landing_error",
                          "min_median_landing_error_within_reach", "max_median_landing_error_within_reach",
                          "min_median_seed_landing_error_within_reach", "max_median_seed_landing_error_within_reach",
                          "min_touchdown_height_range"})
    EXPECT_NE(std::find(flagged.begin(), flagged.end(), key), flagged.end()) << key;
  // Over every step, or every seed: not after the skip.
  for (const char* key : {"min_steps", "min_survival_rate", "max_survival_rate", "min_fall_step", "max_fall_step"})
    EXPECT_EQ(std::find(flagged.begin(), flagged.end(), key), flagged.end()) << key;
}

TEST(StepsAfterSkip, EveryFlaggedExpectationNeedsAStepLeftAndNoOtherDoes) {
  for (const auto& [key, after_skip] : allExpectations()) {
    const Experiment e = fiveStepsExpecting({key});
    EXPECT_EQ(skipError(e, 4), "") << key;  // one step left
    if (after_skip)
      EXPECT_NE(skipError(e, 5).find("sim.skip_steps = 5 leaves none of the 5 steps for the statistics expect." + key +
                                     " checks: sim.skip_steps must be < steps"),
                std::string::npos)
          << key << ": " << skipError(e, 5);
    else
      EXPECT_EQ(skipError(e, 5), "") << key;
  }
}

TEST(StepsAfterSkip, TheMessageNamesTheFirstSuchKeyInSchemaOrder) {
  const Experiment e = fiveStepsExpecting({"min_steps", "min_touchdown_height_range", "max_step"});
  EXPECT_NE(skipError(e, 7).find("the statistics expect.max_step checks"), std::string::npos) << skipError(e, 7);
}

}  // namespace
