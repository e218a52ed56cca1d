#include "expectations.hpp"

#include <optional>
#include <stdexcept>
#include <type_traits>

#include "config/describe.hpp"
#include "markdown_table.hpp"

namespace pab::runner {

namespace {

enum class Relation { at_least, at_most, equal };

void check(std::vector<Verdict>& out, const Metrics& metrics, const char* key, const char* metric,
           Relation relation, double limit) {
  const double* value = metrics.find(metric);
  if (!value) throw std::logic_error(std::string("expectation ") + key + " needs metric " + metric);
  Verdict v{std::string("expect.") + key, metric,
            relation == Relation::at_least ? ">=" : relation == Relation::at_most ? "<=" : "==",
            limit, *value, false};
  v.passed = relation == Relation::at_least ? *value >= limit
             : relation == Relation::at_most ? *value <= limit
                                             : *value == limit;
  out.push_back(v);
}

}  // namespace

std::vector<Verdict> evaluate(const Expectations& e, const Metrics& m) {
  std::vector<Verdict> out;
  if (e.min_steps) check(out, m, "min_steps", "min_steps_completed", Relation::at_least, *e.min_steps);
  if (e.min_survival_rate) check(out, m, "min_survival_rate", "survival_rate", Relation::at_least, *e.min_survival_rate);
  if (e.max_survival_rate) check(out, m, "max_survival_rate", "survival_rate", Relation::at_most, *e.max_survival_rate);
  if (e.max_lateral_velocity) check(out, m, "max_lateral_velocity", "max_abs_ydot", Relation::at_most, *e.max_lateral_velocity);
  if (e.max_typical_window_lateral_velocity)
    check(out, m, "max_typical_window_lateral_velocity", "typical_window_abs_ydot", Relation::at_most,
          *e.max_typical_window_lateral_velocity);
  if (e.max_lateral_position) check(out, m, "max_lateral_position", "max_abs_y", Relation::at_most, *e.max_lateral_position);
  if (e.max_step) check(out, m, "max_step", "max_step", Relation::at_most, *e.max_step);
  if (e.ball_inside_feasible)
    check(out, m, "ball_inside_feasible", "analysis_ball_inside_feasible", Relation::equal,
          *e.ball_inside_feasible ? 1.0 : 0.0);
  if (e.min_fall_step) check(out, m, "min_fall_step", "min_fall_step", Relation::at_least, *e.min_fall_step);
  if (e.max_fall_step) {
    // No seed fell: the metric is -1, which must not pass an upper bound.
    check(out, m, "max_fall_step", "max_fall_step", Relation::at_most, *e.max_fall_step);
    if (*m.find("max_fall_step") < 0.0) out.back().passed = false;
  }
  if (e.min_peak_lateral_velocity)
    check(out, m, "min_peak_lateral_velocity", "min_peak_abs_ydot", Relation::at_least, *e.min_peak_lateral_velocity);
  if (e.min_lateral_estimation_error)
    check(out, m, "min_lateral_estimation_error", "min_lateral_estimation_error", Relation::at_least,
          *e.min_lateral_estimation_error);
  if (e.max_lateral_estimation_error)
    check(out, m, "max_lateral_estimation_error", "max_lateral_estimation_error", Relation::at_most,
          *e.max_lateral_estimation_error);
  if (e.min_median_landing_error)
    check(out, m, "min_median_landing_error", "min_median_landing_error", Relation::at_least,
          *e.min_median_landing_error);
  if (e.max_median_landing_error)
    check(out, m, "max_median_landing_error", "median_landing_error", Relation::at_most, *e.max_median_landing_error);
  if (e.min_median_landing_error_within_reach)
    check(out, m, "min_median_landing_error_within_reach", "min_median_landing_error_within_reach", Relation::at_least,
          *e.min_median_landing_error_within_reach);
  if (e.min_touchdown_height_range)
    check(out, m, "min_touchdown_height_range", "touchdown_height_range", Relation::at_least,
          *e.min_touchdown_height_range);
  if (e.max_median_landing_error_within_reach)
    check(out, m, "max_median_landing_error_within_reach", "median_landing_error_within_reach", Relation::at_most,
          *e.max_median_landing_error_within_reach);
  if (e.min_median_seed_landing_error_within_reach)
    check(out, m, "min_median_seed_landing_error_within_reach", "median_seed_landing_error_within_reach",
          Relation::at_least, *e.min_median_seed_landing_error_within_reach);
  if (e.max_median_seed_landing_error_within_reach)
    check(out, m, "max_median_seed_landing_error_within_reach", "median_seed_landing_error_within_reach",
          Relation::at_most, *e.max_median_seed_landing_error_within_reach);
  return out;
}

bool allPassed(const std::vector<Verdict>& verdicts) {
  for (const auto& v : verdicts)
    if (!v.passed) return false;
  return true;
}

namespace {

// The numeric expectations set, by name (true/false ones have no bounds).
struct SetBounds {
  std::map<std::string, double> values;
  template <class T>
  void field(const char* name, std::optional<T>& value, const config::FieldMeta&) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
      if (value) values[name] = static_cast<double>(*value);
  }
};

std::string locationText(const SourceLocation& at) {
  std::string text = at.file;
  if (at.line > 0 && !at.file.starts_with("--set")) text += ":" + std::to_string(at.line);
  return text;
}

}  // namespace

void requireConsistentBounds(const Expectations& expect, const std::map<std::string, SourceLocation>& origins) {
  SetBounds set;
  Expectations copy = expect;  // describe() takes its fields by reference
  copy.describe(set);
  for (const auto& [name, low] : set.values) {
    if (!name.starts_with("min_")) continue;
    const auto high = set.values.find("max_" + name.substr(4));
    if (high == set.values.end() || low <= high->second) continue;
    const std::string min_key = "expect." + name, max_key = "expect." + high->first;
    const SourceLocation min_at = origins.contains(min_key) ? origins.at(min_key) : SourceLocation{};
    const SourceLocation max_at = origins.contains(max_key) ? origins.at(max_key) : SourceLocation{};
    // Blame the --set if one of them is (the file's value is the older one).
    const bool blame_max = max_at.file.starts_with("--set") && !min_at.file.starts_with("--set");
    const SourceLocation& other = blame_max ? min_at : max_at;
    throw InputError(blame_max ? max_at : min_at,
                     min_key + " = " + metricText(low) + " is above " + max_key + " = " + metricText(high->second) +
                         (other.file.empty() ? "" : " (" + locationText(other) + ")") + ": no run can meet both");
  }
}

}  // namespace pab::runner
