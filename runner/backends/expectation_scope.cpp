#include "backends/expectation_scope.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace pab::runner {

namespace {

// The expect: keys an experiment sets, in schema order.
struct SetExpectations {
  std::vector<std::string> keys;
  template <class T>
  void field(const char* name, std::optional<T>& value, const config::FieldMeta&) {
    if (value) keys.emplace_back(name);
  }
};

}  // namespace

void requireCheckableExpectations(const Experiment& experiment, const std::map<std::string, SourceLocation>& origins,
                                  std::string_view backend, std::span<const std::string_view> checkable,
                                  std::string_view why) {
  SetExpectations set;
  Expectations expect = experiment.expect;
  expect.describe(set);
  for (const std::string& key : set.keys) {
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
  const char* checked = e.expect.max_lateral_velocity       ? "expect.max_lateral_velocity"
                        : e.expect.max_typical_window_lateral_velocity ? "expect.max_typical_window_lateral_velocity"
                        : e.expect.max_lateral_position     ? "expect.max_lateral_position"
                        : e.expect.max_step                 ? "expect.max_step"
                        : e.expect.min_median_landing_error ? "expect.min_median_landing_error"
                        : e.expect.max_median_landing_error ? "expect.max_median_landing_error"
                        : e.expect.min_median_landing_error_within_reach ? "expect.min_median_landing_error_within_reach"
                        : e.expect.max_median_landing_error_within_reach ? "expect.max_median_landing_error_within_reach"
                        : e.expect.min_median_seed_landing_error_within_reach ? "expect.min_median_seed_landing_error_within_reach"
                        : e.expect.max_median_seed_landing_error_within_reach ? "expect.max_median_seed_landing_error_within_reach"
                        : e.expect.min_touchdown_height_range ? "expect.min_touchdown_height_range"
                                                            : nullptr;
  if (!checked) return;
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
