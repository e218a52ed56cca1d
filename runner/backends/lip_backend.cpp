#include "backends/lip_backend.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "backends/expectation_scope.hpp"
#include "backends/phase_path_window.hpp"
#include "backends/sim_backend_config.hpp"  // originOf
#include "backends/sim_seed_stats.hpp"
#include "backends/unread_sections.hpp"
#include "common/no_data.hpp"
#include "config/yaml_writer.hpp"
#include "planner/uncertainty.hpp"

namespace pab::runner {

LipSimulation lipSimulation(const Experiment& e) { return {e.planner, e.lip, e.noise, e.steps}; }

namespace {

constexpr std::string_view kLipExpectations[] = {"min_steps",    "min_survival_rate", "max_survival_rate",
                                                 "max_lateral_velocity", "max_lateral_position", "max_step",
                                                 "ball_inside_feasible"};

}  // namespace

void validateLipExperiment(const Experiment& e, const std::map<std::string, SourceLocation>& origins) {
  requireCheckableExpectations(e, origins, "lip", kLipExpectations,
                               "a closed-loop claim, which needs backend sim");
  requireStepsAfterSkip(e, origins, "lip.skip_steps", e.lip.skip_steps);
  // A closed-loop value given to the LIP would change nothing: say so rather
  // than run as if it had.
  const Experiment defaults;
  rejectUnreadSections("lip",
                       {{"sim", config::toYaml(e.sim, false), config::toYaml(defaults.sim, false)},
                        {"hardware", config::toYaml(e.hardware, false), config::toYaml(defaults.hardware, false)}},
                       origins);
}

LipBackend::LipBackend(const Experiment& e)
    : sim_(lipSimulation(e)),
      first_seed_(e.seed),
      seeds_(e.seeds),
      logged_seeds_(std::min(e.log.seeds, e.seeds)),
      analysis_(uncertaintyParams(e)),
      bounds_(errorBounds(e)) {}

std::vector<LogColumn> LipBackend::columns() const {
  return {
      {"seed", "", "random seed of this realisation", first_seed_},
      {"step", "", "foot switch index k"},
      {"time", "s", "k T"},
      {"x", "m", "CoM x at the switch (world)"},
      {"xdot", "m/s", "CoM x velocity at the switch"},
      {"y", "m", "CoM y at the switch (world)"},
      {"ydot", "m/s", "CoM y velocity at the switch"},
      {"delta_x", "m", "observation error, x position"},
      {"delta_xdot", "m/s", "observation error, x velocity"},
      {"delta_y", "m", "observation error, y position"},
      {"delta_ydot", "m/s", "observation error, y velocity"},
      {"eta_x", "m", "landing error, x"},
      {"eta_y", "m", "landing error, y"},
      {"foot_x", "m", "actual landing location x (world)"},
      {"foot_y", "m", "actual landing location y (world)"},
      {"step_x", "m", "foot_x - x"},
      {"step_y", "m", "foot_y - y"},
      {"fell", "", "1 if this step exceeds the step limit (the last row of its seed)"},
  };
}

Metrics LipBackend::run(LogSink& log, const RunControl& control) {
  const std::uint64_t total = static_cast<std::uint64_t>(seeds_) * static_cast<std::uint64_t>(sim_.steps);
  std::uint64_t done = 0;
  int seeds_run = 0, survived = 0;
  int min_completed = std::numeric_limits<int>::max();
  double sum_completed = 0.0;
  LipSeedOutcome worst;  // element-wise maxima over all seeds
  bool any_counted = false;
  // Per seed, for the distribution over seeds: its largest |ydot| and its
  // typical four-step window (phase_path_window.hpp), the statistics a
  // closed-loop run of the same length reports for its one seed.
  std::vector<double> seed_max_ydot, seed_window_ydot, abs_ydot;
  abs_ydot.reserve(static_cast<std::size_t>(sim_.steps));
  bool stopped = false;

  for (int s = 0; s < seeds_ && !stopped && !control.stopRequested(); ++s) {
    const std::uint64_t seed = first_seed_ + static_cast<std::uint64_t>(s);
    const bool logged = s < logged_seeds_;
    std::array<double, 18> row{};
    abs_ydot.clear();
    const LipSeedOutcome outcome = simulateLipSeed(sim_, seed, [&](const LipStepRecord& r) {
      if (logged) {
        row = {static_cast<double>(s), static_cast<double>(r.index), r.time,  // the seed column: first_seed_ + s
               r.state.position.x(), r.state.velocity.x(), r.state.position.y(), r.state.velocity.y(),
               r.delta_position.x(), r.delta_velocity.x(), r.delta_position.y(), r.delta_velocity.y(),
               r.eta.x(), r.eta.y(), r.foot.x(), r.foot.y(), r.step.x(), r.step.y(), r.fell ? 1.0 : 0.0};
        log.row(row);
      }
      if (!r.fell && r.index >= sim_.lip.skip_steps) abs_ydot.push_back(std::abs(r.state.velocity.y()));
      if ((++done & 1023) == 0 && control.progress) control.progress(done, total);
      return !control.stopRequested();
    });
    // A seed cut short by Ctrl-C is logged up to its last step but left out
    // of the metrics, which cover whole seeds only.
    if (outcome.stopped) {
      stopped = true;
      break;
    }
    done = static_cast<std::uint64_t>(s + 1) * static_cast<std::uint64_t>(sim_.steps);
    ++seeds_run;
    survived += outcome.survived ? 1 : 0;
    min_completed = std::min(min_completed, outcome.steps_completed);
    sum_completed += outcome.steps_completed;
    worst.max_abs_position = worst.max_abs_position.cwiseMax(outcome.max_abs_position);
    worst.max_abs_velocity = worst.max_abs_velocity.cwiseMax(outcome.max_abs_velocity);
    worst.max_step = std::max(worst.max_step, outcome.max_step);
    any_counted = any_counted || outcome.steps_counted > 0;
    if (outcome.steps_counted > 0) seed_max_ydot.push_back(outcome.max_abs_velocity.y());
    seed_window_ydot.push_back(typicalWindowPeak(abs_ydot));
  }
  if (control.progress) control.progress(done, total);

  // Statistics over no seed (Ctrl-C before the first one finished) are no data.
  const auto over_seeds = [&](double v) { return seeds_run ? v : kNoData; };
  const auto over_counted = [&](double v) { return any_counted ? v : kNoData; };
  Metrics m;
  m.set("seeds_run", seeds_run);
  m.set("steps_per_seed", sim_.steps);
  m.set("survival_rate", over_seeds(static_cast<double>(survived) / std::max(seeds_run, 1)));
  m.set("min_steps_completed", seeds_run ? min_completed : 0);
  m.set("mean_steps_completed", over_seeds(sum_completed / std::max(seeds_run, 1)));
  m.set("max_abs_x", over_counted(worst.max_abs_position.x()));
  m.set("max_abs_y", over_counted(worst.max_abs_position.y()));
  m.set("max_abs_xdot", over_counted(worst.max_abs_velocity.x()));
  m.set("max_abs_ydot", over_counted(worst.max_abs_velocity.y()));
  m.set("max_step", over_counted(worst.max_step));
  m.set("p10_seed_max_abs_ydot", quantile(seed_max_ydot, kLowQuantile));
  m.set("median_seed_max_abs_ydot", median(seed_max_ydot));
  m.set("p90_seed_max_abs_ydot", quantile(seed_max_ydot, kHighQuantile));
  m.set("median_seed_typical_window_abs_ydot", median(seed_window_ydot));

  // The paper's analysis for the same parameters (lateral axis), beside the
  // simulation: the Eq. 30 ball and the feasible set it must fit in.
  const planner::UncertaintyAnalysis analysis = planner::analyzeUncertainty(analysis_);
  m.set("analysis_spectral_radius", analysis.spectral_radius);
  setBallMetrics(m, analysis, bounds_);
  return m;
}

}  // namespace pab::runner
