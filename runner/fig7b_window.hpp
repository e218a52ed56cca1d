#pragma once
// Fig. 7(b)'s window of case 2: the lateral phase path between the
// touch-downs of four steps, 20 to 24 (paper Fig. 7b), or of as many of them
// as the run logged, and a title that says which.

#include <string>
#include <utility>
#include <vector>

namespace pab::runner {

struct StepWindow {
  double t0 = 0.0, t1 = 0.0;  // [s] touch-downs of the first and last step drawn
  int first = 0, last = 0;    // the steps drawn, last > first; both 0 when none
  std::string title;          // "Fig. 7(b) case 2: ... of four steps (20 to 24)", or "... no data (...)"
  bool empty() const { return last <= first; }
};

// From the (step, touch-down time [s]) pairs of the run's log.csv (its
// first seed), the window from step `first` to `first + steps`.
StepWindow fig7bWindow(const std::vector<std::pair<int, double>>& touch_downs, int first = 20, int steps = 4);

}  // namespace pab::runner
