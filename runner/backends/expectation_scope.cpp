#include "backends/expectation_scope.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace pab::runner {

namespace {

// The expect: keys an experiment sets, in schema order; with `after_skip`,
// only those whose statistic counts the steps after the skip.
struct SetExpectations {
  bool after_skip = false;
  std::vector<std::string> keys;
  template <class T>
  void field(const char* name, std::optional<T>& value, const config::FieldMeta& meta) {
    if (value && (!after_skip || meta.after_skip)) keys.emplace_back(name);
  }
};

std::vector<std::string> setExpectations(Expectations expect, bool after_skip) {
  SetExpectations set{after_skip, {}};
  expect.describe(set);
  return set.keys;
}

}  // namespace

void requireCheckableExpectations(const Experiment& experiment, const std::map<std::string, SourceLocation>& origins,
                                  std::string_view backend, std::span<const std::string_view> checkable,
                                  std::string_view why) {
  for (const std::string& key : setExpectations(experiment.expect, false)) {
    if (std::find(checkable.begin(), checkable.end(), key) != checkable.end()) continue;
    std::string list;
    for (std::string_view ok : checkable) list += (list.empty() ? "expect." : ", expect.") + std::string(ok);
    const SourceLocation top = originOf(origins, "backend", {});
    throw InputError(originOf(origins, "expect." + key, originOf(origins, "expect", top)),
                     "backend " + std::string(backend) + " cannot check expect." + key + ": " + std::string(why) +
                         " (backend " + std::string(backend) + " checks " + list + ")");
  }
}

void requireStepsAfterSkip(const Experiment& e, const std::map<std::string, SourceLocation>& origins,
                           const std::string& skip_key, int skip_steps) {
  if (skip_steps < e.steps) return;
  const std::vector<std::string> after_skip = setExpectations(e.expect, true);
  if (after_skip.empty()) return;
  const std::string checked = "expect." + after_skip.front();
  // At the skip key, unless only steps came from a --set the user typed.
  const SourceLocation steps_at = originOf(origins, "steps", {});
  const SourceLocation skip_at = originOf(origins, skip_key, originOf(origins, "steps", originOf(origins, checked, {})));
  const bool steps_typed = steps_at.file.starts_with("--set") && !skip_at.file.starts_with("--set");
  throw InputError(steps_typed ? steps_at : skip_at,
                   skip_key + " = " + std::to_string(skip_steps) + " leaves none of the " +
                       std::to_string(e.steps) + " steps for the statistics " + checked +
                       " checks: " + skip_key + " must be < steps");
}

}  // namespace pab::runner
