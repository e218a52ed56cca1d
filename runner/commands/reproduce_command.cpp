// `pab reproduce [--out DIR] [--jobs N] [--quiet] [--no-figures]`: the paper's
// case 1 / case 2 comparison, the 2 x 2, the seeds and the uncertainty
// analysis, as one table of claims (runner/reproduce.hpp).
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <thread>

#include "command_registry.hpp"
#include "common/input_error.hpp"
#include "reproduce.hpp"

namespace {

// This binary, so the children are the same build (argv[0] may be relative
// to a directory the user has since left, /proc/self/exe never is).
std::string selfPath() {
  char buffer[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) throw std::runtime_error("reproduce: cannot find the pab binary (/proc/self/exe)");
  return {buffer, static_cast<std::size_t>(n)};
}

struct ReproduceArgs {
  std::string out;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false;
  bool no_figures = false;
};

void addReproduceCommand(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  auto* cmd = app.add_subcommand(
      "reproduce", "Reproduce the paper: case 1 vs case 2, 20 seeds each, the 2 x 2, Fig. 5-7, one table of claims");
  auto* out = cmd->add_option("--out", args->out,
                              "report directory to create (default results/runs/reproduce-<UTC>; never overwritten; "
                              "results/paper is the committed reference)");
  cmd->add_option("--jobs,-j", args->jobs, "runs at a time, and processes per run for the seeds (default: the number of cores)")->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet,-q", args->quiet, "no progress on stderr");
  cmd->add_flag("--no-figures", args->no_figures, "skip the gnuplot figures");
  cmd->footer("Exit status: 0 every asserted claim holds, 1 a claim failed or a run crashed (the message says which), 2 bad "
             "input, 130 interrupted (SIGINT, SIGTERM or SIGHUP: the runs are stopped, summary.json says what finished).");
  cmd->callback([args, out] {
    pab::runner::ReproduceOptions options;
    if (*out) options.out = args->out;
    options.jobs = args->jobs;
    options.quiet = args->quiet;
    options.figures = !args->no_figures;
    options.self = selfPath();
    options.command_line = pab::cli::invocation();
    const auto result = pab::runner::reproducePaper(options);
    if (result.interrupted) {
      std::fprintf(stderr, "pab: reproduce: %s; what finished is in %s (summary.json: \"complete\": false)\n",
                   result.message.c_str(), result.directory.c_str());
      pab::cli::exitCode() = 130;
      return;
    }
    std::printf("%s\n", result.table.c_str());
    std::printf("%s in %.0f s: %s\n", result.passed ? "reproduced" : "NOT reproduced", result.elapsed,
                result.directory.c_str());
    if (!result.passed) pab::cli::exitCode() = 1;
  });
}

pab::cli::CommandRegistration reproduce_registration{"reproduce", 35, &addReproduceCommand};

}  // namespace
