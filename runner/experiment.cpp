#include "experiment.hpp"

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

}  // namespace pab::runner
