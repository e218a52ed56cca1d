#include "fig7b_window.hpp"

#include <algorithm>
#include <cmath>

namespace pab::runner {

StepWindow fig7bWindow(const std::vector<std::pair<int, double>>& touch_downs, int first, int steps) {
  const std::string prefix = "Fig. 7(b) case 2: lateral phase path ";
  StepWindow w;
  const auto at = [&](int step) {
    const auto it = std::find_if(touch_downs.begin(), touch_downs.end(), [&](const auto& p) { return p.first == step; });
    return it != touch_downs.end() && std::isfinite(it->second) ? it->second : std::nan("");
  };
  // The last of the wanted steps the log has, counting down from first + steps.
  int last = first + steps;
  while (last > first && std::isnan(at(last))) --last;
  if (std::isnan(at(first)) || last == first) {
    w.title = prefix + "of steps " + std::to_string(first) + " to " + std::to_string(first + steps) +
              ": no data (case 2 logged " + std::to_string(touch_downs.size()) + " steps)";
    return w;
  }
  w.first = first;
  w.last = last;
  w.t0 = at(first);
  w.t1 = at(last);
  const int drawn = last - first;
  const std::string count = drawn == 4 ? "four steps" : drawn == 1 ? "one step" : std::to_string(drawn) + " steps";
  w.title = prefix + "of " + count + " (" + std::to_string(first) + " to " + std::to_string(last) + ")";
  if (last < first + steps)
    w.title += "; case 2 logged no step " + std::to_string(first + steps);
  return w;
}

}  // namespace pab::runner
