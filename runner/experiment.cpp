#include "experiment.hpp"

#include <cmath>

#include "backend.hpp"

namespace pab::runner {

planner::UncertaintyParams uncertaintyParams(const Experiment& e) {
  planner::UncertaintyParams p;
  p.gravity = e.planner.gravity;
  p.height = e.planner.height;
  p.t_prime = e.planner.t_prime[kAnalysisAxis];
  p.kappa = e.planner.kappa[kAnalysisAxis];
  p.step_period = e.lip.step_period;
  p.step_limit = e.lip.step_limit;
  return p;
}

planner::ErrorBounds errorBounds(const Experiment& e) { return {e.noise.delta_max, e.noise.eta_max}; }

void setBallMetrics(Metrics& m, const planner::UncertaintyAnalysis& analysis, const planner::ErrorBounds& bounds) {
  const double radius = planner::ballBounds(analysis, bounds).radius;
  const double feasible = analysis.feasible.recursive_inscribed_radius;
  m.set("analysis_ball_radius", radius);
  m.set("analysis_feasible_radius", feasible);
  // No data (an error measured over nothing, NaN) decides nothing.
  m.set("analysis_ball_inside_feasible", std::isnan(radius) ? radius : radius <= feasible ? 1.0 : 0.0);
}

}  // namespace pab::runner
