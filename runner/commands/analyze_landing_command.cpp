// `pab analyze landing RUN`: a run's landing errors split into the swing
// command's shortfall and the servos' tracking (landing_analysis.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analyze_subcommands.hpp"
#include "common/input_error.hpp"
#include "experiment_loader.hpp"
#include "landing_analysis.hpp"

namespace pab::cli {

namespace {

struct LandingOptions {
  std::string run;
  std::vector<double> edges{0.1, 0.15, 0.2, 0.25};
  std::optional<int> skip;  // default: the run's sim.skip_steps
  bool json = false;
};

void runLanding(const LandingOptions& o) {
  namespace fs = std::filesystem;
  const fs::path dir(o.run);
  if (!fs::is_directory(dir)) throw InputError({o.run, 0, 0}, "no such run directory");
  const fs::path log_path = dir / "log.csv", trace_path = dir / "trace.csv", experiment_path = dir / "experiment.yaml";
  pab::runner::LandingAnalysisOptions options;
  options.edges = o.edges;
  if (fs::exists(experiment_path)) {
    const auto resolved = pab::runner::resolveExperiment(experiment_path.string());
    options.skip_steps = resolved.config.sim.skip_steps;
  }
  if (o.skip) options.skip_steps = *o.skip;
  require(options.skip_steps >= 0, "--skip", "must be >= 0 steps");
  if (!fs::exists(trace_path))
    throw InputError({trace_path.string(), 0, 0},
                     "not found: run the experiment with log.trace_every > 0 and log.trace_dynamics: true");
  const pab::runner::TraceTable log = pab::runner::readTraceCsv(log_path);
  const pab::runner::TraceTable trace = pab::runner::readTraceCsv(trace_path);
  const pab::runner::LandingAnalysis a =
      pab::runner::analyzeLandings(log, trace, options, log_path.string(), trace_path.string());

  if (o.json) {
    nlohmann::ordered_json j;
    j["run"] = dir.string();
    j["skip_steps"] = options.skip_steps;
    j["steps"] = a.steps;
    nlohmann::ordered_json bins = nlohmann::ordered_json::array();
    for (const auto& b : a.bins)
      bins.push_back({{"step_from_m", b.low}, {"step_to_m", std::isinf(b.high) ? nlohmann::ordered_json() : nlohmann::ordered_json(b.high)},
                      {"steps", b.steps}, {"swing_time_s", b.swing_time}, {"landed_m", b.landed},
                      {"command_m", b.command}, {"tracking_m", b.tracking},
                      {"command_height_m", b.command_height}});
    j["bins"] = bins;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("Landings of %s: %d steps after the first %d, binned by the planned lateral step\n",
              dir.string().c_str(), a.steps, options.skip_steps);
  std::printf("%18s %6s %15s %12s %13s %13s %16s\n", "lateral step [m]", "steps", "swing time [s]", "landed [m]",
              "command [m]", "tracking [m]", "cmd height [m]");
  for (const auto& b : a.bins) {
    char range[32];
    if (std::isinf(b.high))
      std::snprintf(range, sizeof range, "%.3f -", b.low);
    else
      std::snprintf(range, sizeof range, "%.3f - %.3f", b.low, b.high);
    std::printf("%18s %6d %15.3f %12.4f %13.4f %13.4f %16.4f\n", range, b.steps, b.swing_time, b.landed, b.command,
                b.tracking, b.command_height);
  }
  std::printf("medians per bin; lateral, + outward (away from the stance foot), - short: landed = true landing -\n"
              "target, command = commanded swing foot at the touch-down - target, tracking = true - commanded foot;\n"
              "cmd height = commanded - true foot height at the touch-down (> 0: the foot met the ground early)\n");
}

}  // namespace

void addAnalyzeLandingCommand(CLI::App& analyze) {
  auto* cmd = analyze.add_subcommand(
      "landing", "Where a run's feet land against their target and their command (trace with log.trace_dynamics)");
  auto o = std::make_shared<LandingOptions>();
  cmd->add_option("run", o->run, "run directory of a sim run with log.trace_every > 0 and log.trace_dynamics: true")
      ->required();
  cmd->add_option("--edges", o->edges, "bin edges of the planned lateral step [m], increasing")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option_function<int>("--skip", [o](int v) { o->skip = v; },
                                "leave out each seed's first steps (default: the run's sim.skip_steps)");
  cmd->add_flag("--json", o->json, "print JSON instead of the table");
  cmd->callback([o] { runLanding(*o); });
}

}  // namespace pab::cli
