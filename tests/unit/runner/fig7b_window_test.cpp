// Fig. 7(b)'s title says which steps it draws: four (20 to 24) when case 2
// logged them, fewer when it did not, "no data" when it logged no step 20.
#include <gtest/gtest.h>

#include "fig7b_window.hpp"

namespace pab::runner {
namespace {

// Steps 1..n touching down at 0.5 s, 1.0 s, ...
std::vector<std::pair<int, double>> steps(int n) {
  std::vector<std::pair<int, double>> out;
  for (int k = 1; k <= n; ++k) out.emplace_back(k, 0.5 * k);
  return out;
}

TEST(Fig7bWindow, FourStepsWhenTheLogHasThem) {
  const StepWindow w = fig7bWindow(steps(100));
  EXPECT_EQ(w.first, 20);
  EXPECT_EQ(w.last, 24);
  EXPECT_DOUBLE_EQ(w.t0, 10.0);
  EXPECT_DOUBLE_EQ(w.t1, 12.0);
  EXPECT_EQ(w.title, "Fig. 7(b) case 2: lateral phase path of four steps (20 to 24)");
}

TEST(Fig7bWindow, FewerStepsAreTitledAsTheStepsDrawn) {
  const StepWindow w = fig7bWindow(steps(22));
  EXPECT_FALSE(w.empty());
  EXPECT_EQ(w.last, 22);
  EXPECT_DOUBLE_EQ(w.t1, 11.0);
  EXPECT_EQ(w.title, "Fig. 7(b) case 2: lateral phase path of 2 steps (20 to 22); case 2 logged no step 24");
  EXPECT_EQ(fig7bWindow(steps(21)).title,
            "Fig. 7(b) case 2: lateral phase path of one step (20 to 21); case 2 logged no step 24");
}

TEST(Fig7bWindow, NoStep20OrNoneAfterItIsNoData) {
  for (const int n : {0, 10, 20}) {
    const StepWindow w = fig7bWindow(steps(n));
    EXPECT_TRUE(w.empty()) << n;
    EXPECT_EQ(w.title, "Fig. 7(b) case 2: lateral phase path of steps 20 to 24: no data (case 2 logged " +
                           std::to_string(n) + " steps)");
  }
}

}  // namespace
}  // namespace pab::runner
