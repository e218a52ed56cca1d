// `pab analyze landing RUN`: a run's landing errors split by cause: from the
// log's y_error_ columns (the controller's split) and, with a trace written
// with log.trace_dynamics, into the swing command's shortfall and the
// servos' tracking on the true base (landing_analysis.hpp).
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
    // No trace setting would help: the LIP logs its switches, not landings.
    if (resolved.config.backend == "lip")
      throw InputError({dir.string(), 0, 0}, "a backend lip run: its log.csv has no landing split; analyze landing "
                                             "needs a run of backend sim or hardware");
    // The run's own start transient: each closed-loop backend has its key.
    options.skip_steps = resolved.config.backend == "hardware" ? resolved.config.hardware.skip_steps
                                                               : resolved.config.sim.skip_steps;
  }
  if (o.skip) options.skip_steps = *o.skip;
  require(options.skip_steps >= 0, "--skip", "must be >= 0 steps");
  const pab::runner::TraceTable log = pab::runner::readTraceCsv(log_path);
  std::optional<pab::runner::TraceTable> trace;
  if (fs::exists(trace_path)) {
    trace = pab::runner::readTraceCsv(trace_path);
    if (!pab::runner::usesLandingTrace(*trace)) trace.reset();  // written without log.trace_dynamics
  }
  const pab::runner::LandingAnalysis a = pab::runner::analyzeLandings(
      log, trace ? &*trace : nullptr, options, log_path.string(), trace_path.string());

  const auto number = [](double v) { return std::isnan(v) ? nlohmann::ordered_json() : nlohmann::ordered_json(v); };
  if (o.json) {
    nlohmann::ordered_json j;
    j["run"] = dir.string();
    j["skip_steps"] = options.skip_steps;
    j["steps"] = a.steps;
    nlohmann::ordered_json bins = nlohmann::ordered_json::array();
    for (const auto& b : a.bins)
      bins.push_back({{"step_from_m", b.low}, {"step_to_m", std::isinf(b.high) ? nlohmann::ordered_json() : nlohmann::ordered_json(b.high)},
                      {"steps", b.steps}, {"landed_m", number(b.landed)},
                      {"base_prediction_m", number(b.base_prediction)}, {"tilt_m", number(b.tilt)},
                      {"unfinished_swing_m", number(b.unfinished_swing)},
                      {"joint_tracking_m", number(b.joint_tracking)}, {"estimation_m", number(b.estimation)},
                      {"swing_time_s", number(b.swing_time)}, {"command_m", number(b.command)},
                      {"tracking_m", number(b.tracking)}, {"command_height_m", number(b.command_height)}});
    j["bins"] = bins;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("Landings of %s: %d steps after the first %d, binned by the planned lateral step%s\n",
              dir.string().c_str(), a.steps, options.skip_steps, trace ? "" : " (no trace.csv with log.trace_dynamics: the log's split only)");
  const auto cell = [](double v) {
    char text[16];
    if (std::isnan(v))
      std::snprintf(text, sizeof text, "-");
    else
      std::snprintf(text, sizeof text, "%.4f", v);
    return std::string(text);
  };
  std::printf("%16s %5s %9s | %9s %9s %9s %9s %9s | %9s %9s %9s %9s\n", "lateral step [m]", "steps", "landed",
              "base", "tilt", "unfinish", "joints", "estimate", "swing [s]", "command", "tracking", "cmd z");
  for (const auto& b : a.bins) {
    char range[32];
    if (std::isinf(b.high))
      std::snprintf(range, sizeof range, "%.3f -", b.low);
    else
      std::snprintf(range, sizeof range, "%.3f - %.3f", b.low, b.high);
    std::printf("%16s %5d %9s | %9s %9s %9s %9s %9s | %9s %9s %9s %9s\n", range, b.steps, cell(b.landed).c_str(),
                cell(b.base_prediction).c_str(), cell(b.tilt).c_str(), cell(b.unfinished_swing).c_str(),
                cell(b.joint_tracking).c_str(), cell(b.estimation).c_str(), cell(b.swing_time).c_str(),
                cell(b.command).c_str(), cell(b.tracking).c_str(), cell(b.command_height).c_str());
  }
  std::printf(
      "medians per bin [m]; lateral, + outward (away from the stance foot), - short; landed = true landing - target.\n"
      "The log's split of landed (they add up to it step by step, not as medians): base = the base not where the\n"
      "planner predicted; tilt = the base's tilt less Eq. 31's correction; unfinish = the contact switch ending the\n"
      "swing before its trajectory; joints = the joints short of their command; estimate = the estimated foot's error.\n"
      "With a trace (log.trace_dynamics), on the true base: swing = single-support time; command = commanded foot at\n"
      "the touch-down - target; tracking = true - commanded foot; cmd z = commanded - true foot height (> 0: early)\n");
}

}  // namespace

void addAnalyzeLandingCommand(CLI::App& analyze) {
  auto* cmd = analyze.add_subcommand(
      "landing", "Why a run's feet land off their target: the log's split by cause, and the trace's command and tracking");
  auto o = std::make_shared<LandingOptions>();
  cmd->add_option("run", o->run,
                  "run directory (its log.csv; and its trace.csv when written with log.trace_every > 0 and "
                  "log.trace_dynamics: true)")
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
