#pragma once
// The `expect:` block evaluated against a run's metrics: one verdict per
// expectation that is set.

#include <map>
#include <string>
#include <vector>

#include "common/input_error.hpp"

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

// No run meets both expect.min_X and expect.max_X when min_X > max_X (every
// pair bounds one metric, the smallest and the largest over the seeds):
// throws InputError at the one given last (a --set over a file), naming both.
void requireConsistentBounds(const Expectations& expect, const std::map<std::string, SourceLocation>& origins);

}  // namespace pab::runner
