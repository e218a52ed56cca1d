#pragma once
// The `expect:` block evaluated against a run's metrics: one verdict per
// expectation that is set.

#include <string>
#include <vector>

#include "backend.hpp"
#include "experiment.hpp"

namespace pab::runner {

struct Verdict {
  std::string key;     // "expect.min_steps"
  std::string metric;  // the metric it reads, "min_steps_completed"
  std::string relation;  // ">=", "<=", "=="
  double limit = 0.0;
  double value = 0.0;
  bool passed = false;
};

// Throws std::logic_error if an expectation names a metric the backend does
// not report (a programming error, caught by the tests).
std::vector<Verdict> evaluate(const Expectations& expect, const Metrics& metrics);

bool allPassed(const std::vector<Verdict>& verdicts);

}  // namespace pab::runner
