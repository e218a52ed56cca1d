// `pab run NAME|FILE [--set key=value]... [--seed N] [--out DIR] [--jobs N] [--quiet]`
#include <algorithm>
#include <cstdio>

#include "command_registry.hpp"
#include "markdown_table.hpp"
#include "run_experiment.hpp"

namespace {

struct RunArgs {
  std::string experiment;
  std::vector<std::string> overrides;
  std::uint64_t seed = 0;
  std::string out;
  bool quiet = false;
  bool no_figures = false;
  int jobs = 1;
};

void addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run an experiment into a new run directory");
  cmd->add_option("experiment", args->experiment, "embedded experiment name or path to a .yaml file")->required();
  cmd->add_option("--set", args->overrides, "override a key, e.g. --set planner.kappa=[0.1,0.1]")
      ->type_name("KEY=VALUE")->allow_extra_args(false);
  auto* seed = cmd->add_option("--seed", args->seed, "first random seed (overrides `seed`)")
                   ->check(pab::cli::kWholeNumber);
  auto* out = cmd->add_option("--out", args->out, "run directory to create (default results/runs/<name>-<UTC>-s<seed>)");
  cmd->add_option("--jobs,-j", args->jobs,
                  "backend sim: run the seeds in this many processes (same results as 1; default 1)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet,-q", args->quiet, "no progress and no summary on the terminal");
  cmd->add_flag("--no-figures", args->no_figures, "skip the gnuplot figures");
  cmd->footer(
      "Exit status: 0 all expectations hold; 1 an expectation failed, the run failed (a lost link, a failed write: "
      "run.json's status and message say which) or could not start (no robot answered, or hardware.local_port is in "
      "use); 2 bad input (nothing written); 130 interrupted (SIGINT, SIGTERM or SIGHUP: the run stops after its "
      "step, run.json says interrupted).");
  cmd->callback([args, seed, out] {
    pab::runner::RunOptions options;
    options.experiment = args->experiment;
    options.overrides = args->overrides;
    if (*seed) options.seed = args->seed;
    if (*out) options.out = args->out;
    options.quiet = args->quiet;
    options.figures = !args->no_figures;
    options.jobs = args->jobs;
    options.command_line = pab::cli::invocation();
    const auto result = pab::runner::runExperiment(options);
    if (!args->quiet) {
      using pab::runner::metricText;
      int width = 0;  // the longest name's, so the values line up
      for (const auto& entry : result.metrics.values) width = std::max(width, static_cast<int>(entry.first.size()));
      for (const auto& [name, value] : result.metrics.values)
        std::printf("  %-*s %s\n", width, name.c_str(), metricText(value).c_str());
      // An interrupted run's metrics are of the seeds and steps it finished:
      // its expectations are shown, not judged (summary.json: not passed).
      const bool interrupted = result.status == pab::runner::RunStatus::interrupted;
      for (const auto& v : result.verdicts)
        std::printf("  %-4s %s: %s %s %.6g (is %s%s)\n", interrupted ? "-" : v.passed ? "ok" : "FAIL", v.key.c_str(),
                    v.metric.c_str(), v.relation.c_str(), v.limit, metricText(v.value).c_str(),
                    interrupted ? "; not judged: interrupted" : "");
      // The outcome in words: a run without expectations exits 0 however it
      // ends. Not for an interrupted run: its metrics are of the seeds that
      // finished, and "every seed completed" would read as the whole run.
      if (const std::string outcome = pab::runner::outcomeLine(result.metrics);
          !outcome.empty() && result.status != pab::runner::RunStatus::interrupted)
        std::printf("%s\n", outcome.c_str());
      if (!result.note.empty()) std::printf("note: %s\n", result.note.c_str());
      std::printf("%s: %s\n", std::string(pab::runner::statusName(result.status)).c_str(),
                  result.directory.c_str());
    }
    // Said even with --quiet: the run directory does not hold a whole run.
    if (result.status == pab::runner::RunStatus::failed)
      std::fprintf(stderr, "pab: the run failed: %s\n", result.message.c_str());
    pab::cli::exitCode() = result.exit_code;
  });
}

pab::cli::CommandRegistration run_registration{"run", 40, &addRunCommand};

}  // namespace
