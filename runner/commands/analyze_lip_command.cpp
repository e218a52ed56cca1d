// `pab analyze lip RUN`: how far a simulated run's single support is from the
// LIP the planner predicts with (lip_residual.hpp), from its dynamics trace.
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
#include "lip_residual.hpp"

namespace pab::cli {

namespace {

struct LipOptions {
  std::string run;  // run directory or its trace.csv
  std::string axis = "y";
  double bin = 0.03;                 // [s]
  std::optional<double> after;       // [s] default: the release + 1 s
  std::optional<double> height, gravity;  // default: the run's planner
  bool json = false;
};

void runLip(const LipOptions& o) {
  require(o.axis == "x" || o.axis == "y", "--axis", "must be x or y (got '" + o.axis + "')");
  require(std::isfinite(o.bin) && o.bin > 0.0, "--bin", "must be > 0 s (got " + number(o.bin) + ")");
  namespace fs = std::filesystem;
  const fs::path given(o.run);
  if (!fs::exists(given)) throw InputError({o.run, 0, 0}, "no such run directory or trace file");
  const fs::path trace_path = fs::is_directory(given) ? given / "trace.csv" : given;
  const fs::path experiment_path = trace_path.parent_path() / "experiment.yaml";
  std::optional<pab::runner::ResolvedExperiment> resolved;
  if (fs::exists(experiment_path)) {
    resolved = pab::runner::resolveExperiment(experiment_path.string());
    // The test needs the true dynamics only the simulator has.
    if (resolved->config.backend != "sim")
      throw InputError({trace_path.parent_path().string(), 0, 0},
                       "a backend " + resolved->config.backend + " run: analyze lip needs a backend sim run's "
                       "trace.csv with log.trace_dynamics: true");
  }
  if (!fs::exists(trace_path))
    throw InputError({trace_path.string(), 0, 0},
                     "not found: run the experiment with log.trace_every > 0 and log.trace_dynamics: true");
  pab::runner::LipResidualOptions options;
  options.axis = o.axis[0];
  options.bin = o.bin;
  if (resolved) {
    options.gravity = resolved->config.planner.gravity;
    options.height = resolved->config.planner.height;
    options.after = resolved->robot.config.timing.release_time + 1.0;  // past the release's first steps
  } else if (!o.height || !o.gravity || !o.after) {
    throw InputError({experiment_path.string(), 0, 0},
                     "not found: give --height, --gravity and --after for a trace without its run directory");
  }
  if (o.height) options.height = *o.height;
  if (o.gravity) options.gravity = *o.gravity;
  if (o.after) options.after = *o.after;
  require(std::isfinite(options.height) && options.height > 0.0, "--height", "must be > 0 m");
  require(std::isfinite(options.gravity) && options.gravity > 0.0, "--gravity", "must be > 0 m/s^2");
  const pab::runner::TraceTable trace = pab::runner::readTraceCsv(trace_path);
  const pab::runner::LipResidual r = pab::runner::lipResidual(trace, options, trace_path.string());

  if (o.json) {
    nlohmann::ordered_json j;
    j["trace"] = trace_path.string();
    j["axis"] = o.axis;
    j["after_s"] = options.after;
    j["samples"] = r.samples;
    j["swings"] = r.swings;
    j["mass_kg"] = r.mass;
    j["lip_stiffness_1_s2"] = r.lip_stiffness;
    j["fitted_stiffness_1_s2"] = r.fitted_stiffness;
    nlohmann::ordered_json bins = nlohmann::ordered_json::array();
    for (const auto& b : r.bins)
      bins.push_back({{"start_s", b.start}, {"end_s", b.end}, {"samples", b.samples}, {"offset_m", b.offset},
                      {"stiffness_1_s2", b.stiffness}, {"cmp_minus_foot_m", b.intercept},
                      {"normal_force_N", b.normal_force}});
    j["bins"] = bins;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("LIP check of %s, %s axis, single support after t = %g s: %d samples over %d swings\n",
              trace_path.string().c_str(), o.axis.c_str(), options.after, r.samples, r.swings);
  std::printf("mass from the trace %.3f kg; the LIP's g / h = %.3f 1/s^2; least squares F/M = k d: k = %.3f 1/s^2\n",
              r.mass, r.lip_stiffness, r.fitted_stiffness);
  std::printf("%16s %8s %14s %18s %16s %9s\n", "swing time [s]", "samples", "|CoM-foot| [m]", "stiffness [1/s^2]",
              "CMP-foot [m]", "F_z [N]");
  for (const auto& b : r.bins)
    std::printf("%7.3f - %6.3f %8d %14.4f %18.2f %16.4f %9.1f\n", b.start, b.end, b.samples, b.offset, b.stiffness,
                b.intercept, b.normal_force);
  std::printf("stiffness: CoM acceleration per metre of CoM offset from the stance foot (the LIP: g / h);\n"
              "CMP-foot: where the line through the CoM along the ground force meets the foot's height, from the\n"
              "stance foot, + toward the CoM (the LIP: 0; elsewhere the gravity moment turns the body instead)\n");
}

}  // namespace

void addAnalyzeLipCommand(CLI::App& analyze) {
  auto* cmd = analyze.add_subcommand(
      "lip", "How far a run's single support is from the LIP the planner assumes (trace with log.trace_dynamics)");
  auto o = std::make_shared<LipOptions>();
  cmd->add_option("run", o->run, "run directory (or its trace.csv) of a sim run with log.trace_dynamics: true")
      ->required();
  cmd->add_option("--axis", o->axis, "horizontal axis x or y")->capture_default_str();
  cmd->add_option("--bin", o->bin, "width of the swing-time bins [s]")->capture_default_str();
  cmd->add_option_function<double>("--after", [o](double v) { o->after = v; },
                                   "ignore rows before this time [s] (default: the release + 1 s)");
  cmd->add_option_function<double>("--height", [o](double v) { o->height = v; },
                                   "LIP height h [m] (default: the run's planner.height)");
  cmd->add_option_function<double>("--gravity", [o](double v) { o->gravity = v; },
                                   "gravity [m/s^2] (default: the run's planner.gravity)");
  cmd->add_flag("--json", o->json, "print JSON instead of the table");
  cmd->callback([o] { runLip(*o); });
}

}  // namespace pab::cli
