#include "expectations.hpp"

#include <stdexcept>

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
  if (e.max_lateral_position) check(out, m, "max_lateral_position", "max_abs_y", Relation::at_most, *e.max_lateral_position);
  if (e.max_step) check(out, m, "max_step", "max_step", Relation::at_most, *e.max_step);
  if (e.ball_inside_feasible)
    check(out, m, "ball_inside_feasible", "analysis_ball_inside_feasible", Relation::equal,
          *e.ball_inside_feasible ? 1.0 : 0.0);
  return out;
}

bool allPassed(const std::vector<Verdict>& verdicts) {
  for (const auto& v : verdicts)
    if (!v.passed) return false;
  return true;
}

}  // namespace pab::runner
