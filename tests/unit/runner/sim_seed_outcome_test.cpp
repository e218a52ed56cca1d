// The message a `--jobs` worker sends per seed: decoding an encoded outcome
// gives it back exactly (ragged rows, empty tables, NaN included), and a
// truncated, padded or corrupt message is refused rather than misread.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "backends/sim_seed_outcome.hpp"

namespace {

using pab::runner::decodeSeedOutcome;
using pab::runner::encodeSeedOutcome;
using Outcome = pab::runner::SimStepBackend::SeedOutcome;

Outcome sample() {
  Outcome o;
  o.n.steps = 37;
  o.n.fall_step = 36;
  o.n.median_landing = std::numeric_limits<double>::quiet_NaN();  // "no data"
  o.n.typical_window_ydot = 0.0980237;
  o.log_rows = {{1, 2, 3.5}, {}, {4, -5e-300}};
  o.trace_rows = {};
  return o;
}

TEST(SeedOutcomeMessage, DecodesToTheEncodedOutcome) {
  const Outcome in = sample();
  Outcome out;
  out.log_rows = {{9, 9}};  // stale content is replaced
  EXPECT_EQ(decodeSeedOutcome(encodeSeedOutcome(17, in), out), 17u);
  EXPECT_EQ(out.n.steps, 37);
  EXPECT_EQ(out.n.fall_step, 36);
  EXPECT_TRUE(std::isnan(out.n.median_landing));
  EXPECT_EQ(out.n.typical_window_ydot, 0.0980237);
  EXPECT_EQ(out.log_rows, in.log_rows);
  EXPECT_TRUE(out.trace_rows.empty());
}

TEST(SeedOutcomeMessage, RefusesATruncatedOrPaddedMessage) {
  const std::vector<double> msg = encodeSeedOutcome(3, sample());
  Outcome out;
  for (std::size_t cut = 0; cut < msg.size(); ++cut) {
    const std::vector<double> truncated(msg.begin(), msg.begin() + static_cast<std::ptrdiff_t>(cut));
    EXPECT_THROW(decodeSeedOutcome(truncated, out), std::runtime_error) << "cut at " << cut;
  }
  std::vector<double> padded = msg;
  padded.push_back(0.0);
  EXPECT_THROW(decodeSeedOutcome(padded, out), std::runtime_error);
}

// A seed, row count or row width that is no index (NaN, negative, huge, a
// fraction) is refused before its cast to size_t, which would be undefined.
TEST(SeedOutcomeMessage, RefusesACorruptSeedCountOrWidth) {
  const std::vector<double> msg = encodeSeedOutcome(3, sample());
  const std::size_t numbers = sizeof(Outcome::Numbers) / sizeof(double);
  const std::size_t seed = 0, log_count = 1 + numbers, first_width = log_count + 1;
  ASSERT_EQ(msg[log_count], 3.0);  // sample()'s three log rows
  ASSERT_EQ(msg[first_width], 3.0);
  Outcome out;
  for (const std::size_t at : {seed, log_count, first_width})
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), -1.0, -0.5, 1e300,
                             std::numeric_limits<double>::infinity(), 2.5}) {
      std::vector<double> corrupt = msg;
      corrupt[at] = bad;
      EXPECT_THROW(decodeSeedOutcome(corrupt, out), std::runtime_error) << "value " << bad << " at " << at;
    }
}

}  // namespace
