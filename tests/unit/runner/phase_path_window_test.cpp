// The typical four-step window (Fig. 7b) against windows counted by hand and
// a brute-force median over every window (the mean of the two middle
// ones for an even count).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "backends/phase_path_window.hpp"

namespace {

using pab::runner::typicalWindowPeak;

TEST(PhasePathWindow, MedianOfTheWindowsLargestValues) {
  // Windows of 4: {.1 .2 .05 .05} -> .2, {.2 .05 .05 .05} -> .2, {.05 .05 .05 .3} -> .3.
  EXPECT_DOUBLE_EQ(typicalWindowPeak({0.1, 0.2, 0.05, 0.05, 0.05, 0.3}), 0.2);
  // One spike in a long calm run moves four windows only: the typical window stays calm.
  std::vector<double> calm(40, 0.05);
  calm[20] = 0.5;
  EXPECT_DOUBLE_EQ(typicalWindowPeak(calm), 0.05);
  EXPECT_DOUBLE_EQ(typicalWindowPeak({0.3, 0.1}, 1), 0.2);  // window 1: the median of the values
}

TEST(PhasePathWindow, FewerSwitchesThanAWindowIsNoData) {
  EXPECT_TRUE(std::isnan(typicalWindowPeak({0.1, 0.2, 0.3})));
  EXPECT_TRUE(std::isnan(typicalWindowPeak({})));
}

TEST(PhasePathWindow, EqualsTheBruteForceMedian) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 0.3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> v(5 + trial);
    for (double& x : v) x = u(rng);
    std::vector<double> peaks;
    for (std::size_t i = 0; i + 4 <= v.size(); ++i) peaks.push_back(std::max({v[i], v[i + 1], v[i + 2], v[i + 3]}));
    std::sort(peaks.begin(), peaks.end());
    const std::size_t h = peaks.size() / 2;
    const double median = peaks.size() % 2 ? peaks[h] : 0.5 * (peaks[h - 1] + peaks[h]);
    EXPECT_DOUBLE_EQ(typicalWindowPeak(v), median) << "trial " << trial;
  }
}

}  // namespace
