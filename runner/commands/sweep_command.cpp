// `pab sweep SWEEP|EXPERIMENT [--vary KEY=LIST]... [--vary-robot KEY=LIST]... [--set KEY=VALUE]...`
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "command_registry.hpp"
#include "common/input_error.hpp"
#include "config/did_you_mean.hpp"
#include "experiment_loader.hpp"
#include "sweep.hpp"
#include "sweep_file.hpp"

namespace {

struct SweepArgs {
  std::string experiment;
  std::vector<std::string> vary, vary_robot, overrides, metrics;
  std::string out;
  bool quiet = false;
  bool no_figures = false;
  int jobs = 1;
};

// Each --metrics word is comma-separated names; an empty one is a typo.
std::vector<std::string> metricNames(const std::vector<std::string>& words) {
  std::vector<std::string> names;
  for (const std::string& word : words) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = word.find(',', start);
      const std::string name = word.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (name.empty())
        throw pab::InputError({"--metrics", 0, 0}, "'" + word + "' has an empty metric name (give NAME,NAME,...)");
      names.push_back(name);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return names;
}

void addSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run an experiment over a grid of key values, one table of every point's metrics");
  cmd->add_option("experiment", args->experiment,
                  "a named sweep (pab list), a sweep file, or an experiment (name or .yaml file) with --vary")
      ->required();
  cmd->add_option("--vary", args->vary,
                  "an experiment key and its values: KEY=[v1,v2,...], KEY=START:STOP:COUNT (evenly spaced) or "
                  "KEY1,KEY2=[[a1,b1],[a2,b2],...] (keys that move together); several --vary make a grid")
      ->type_name("KEY=LIST")->allow_extra_args(false);
  cmd->add_option("--vary-robot", args->vary_robot,
                  "a key of the robot file and its values, as --vary (e.g. sim.mocap.noise_sigma=[0.002,0.01]): "
                  "each point runs a robot file that extends the experiment's robot")
      ->type_name("KEY=LIST")->allow_extra_args(false);
  cmd->add_option("--set", args->overrides, "override a key at every point, as pab run --set")
      ->type_name("KEY=VALUE")->allow_extra_args(false);
  cmd->add_option("--metrics", args->metrics,
                  "metrics the table shows, comma-separated (default: those the expectations read); "
                  "sweep.csv has every metric")
      ->type_name("NAME,...")->allow_extra_args(false);  // one word each: "--metrics , --out x" keeps --out
  auto* out = cmd->add_option("--out", args->out, "sweep directory to create (default results/sweeps/<name>-sweep-<UTC>)");
  cmd->add_option("--jobs,-j", args->jobs,
                  "processes: each point's seeds in this many when the experiment has several seeds on backend "
                  "sim, otherwise (backend lip, or one seed) this many points at a time (same results as 1; "
                  "default 1)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet,-q", args->quiet, "no progress lines");
  cmd->add_flag("--no-figures", args->no_figures, "skip the gnuplot figures (the sweep's and each point's)");
  cmd->footer("The grid's axes are the --vary ones, then the --vary-robot ones, the last varying fastest (a sweep "
              "file's vary before --vary, its vary_robot before --vary-robot). Exit status: "
              "0 every point's expectations hold, 1 one failed (the table shows which), 2 bad input (nothing "
              "written), 130 interrupted (SIGINT, SIGTERM or SIGHUP: the points running are stopped, the "
              "tables hold the points done).");
  cmd->callback([args, out] {
    // A named sweep (or sweep file) gives the base; the command line adds to it.
    pab::runner::SweepOptions options;
    options.experiment = args->experiment;
    if (auto file = pab::runner::findSweepFile(args->experiment)) {
      options = std::move(file->options);
      options.name = file->name;
    } else if (args->vary.empty() && args->vary_robot.empty()) {
      // Nothing to vary and no sweep of that name: a sweep's name mistyped
      // reads better as that than as "nothing to sweep".
      std::vector<std::string> names;
      for (const auto& sweep : pab::runner::embeddedSweeps()) names.push_back(sweep.name);
      if (const auto match = pab::config::closestMatch(args->experiment, names))
        throw pab::InputError({args->experiment, 0, 0},
                              "no sweep named '" + args->experiment + "' (did you mean '" + *match + "'?)");
      // Not a sweep either: an experiment needs something to vary; anything else is unknown.
      const auto experiments = pab::runner::embeddedExperiments();
      if (!std::filesystem::exists(args->experiment) &&
          std::none_of(experiments.begin(), experiments.end(), [&](const auto& e) { return e.name == args->experiment; }))
        throw pab::InputError({args->experiment, 0, 0},
                              "no sweep or experiment named '" + args->experiment + "'; `pab list` shows them");
    }
    options.overrides.insert(options.overrides.end(), args->overrides.begin(), args->overrides.end());
    std::size_t group = 0;
    for (const auto& axis : options.axes) group = std::max(group, axis.group + 1);
    for (const auto& list : {std::pair{&args->vary, false}, std::pair{&args->vary_robot, true}})
      for (const auto& v : *list.first)
        for (auto& axis : pab::runner::parseSweepAxes(v, list.second, group++)) options.axes.push_back(std::move(axis));
    // The experiment axes (the file's vary, then --vary) before the robot
    // ones (the file's vary_robot, then --vary-robot), as --help says; a
    // group's axes are all of one kind, so each group stays whole.
    std::stable_partition(options.axes.begin(), options.axes.end(), [](const auto& axis) { return !axis.robot; });
    if (!args->metrics.empty()) {
      options.metrics = metricNames(args->metrics);
      options.metric_origins.clear();  // the command line's, not the file's
    }
    if (*out) options.out = args->out;
    options.quiet = args->quiet;
    options.figures = !args->no_figures;
    options.jobs = args->jobs;
    options.command_line = pab::cli::invocation();
    const auto result = pab::runner::runSweep(options);
    std::printf("%s", result.table.c_str());
    if (!args->quiet && !result.metrics_without_figure.empty()) {
      std::string names;
      for (const auto& m : result.metrics_without_figure) names += (names.empty() ? "" : ", ") + m;
      std::printf("no figure for %s: no point has a value\n", names.c_str());
    }
    if (!args->quiet) std::printf("written: %s\n", result.directory.c_str());
    pab::cli::exitCode() = result.exit_code;
  });
}

pab::cli::CommandRegistration sweep_registration{"sweep", 55, &addSweepCommand};

}  // namespace
