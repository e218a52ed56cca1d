// `pab compare RUN_OR_NAME...`: metrics side by side, overlaid figures.
#include <cstdio>

#include "command_registry.hpp"
#include "compare.hpp"

namespace {

struct CompareArgs {
  std::vector<std::string> inputs;
  std::string out;
  bool quiet = false;
  bool no_figures = false;
};

void addCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "Compare runs side by side (running named experiments first)");
  cmd->add_option("runs", args->inputs, "run directories, or experiment names / files to run first")->required();
  auto* out = cmd->add_option("--out", args->out, "directory for compare.md and figures (default results/compare/...)");
  cmd->add_flag("--quiet,-q", args->quiet, "no progress");
  cmd->add_flag("--no-figures", args->no_figures, "skip the gnuplot figures");
  cmd->footer(
      "An experiment named here runs first, as `pab run NAME` would, into results/runs/ (--out names the directory of "
      "compare.md and its figures only).\n"
      "Exit status: 0 the comparison is written (the runs' own verdicts are its table's last row); 1 an experiment "
      "named here could not run (its backend failed to start, a write failed); 2 bad input; 130 interrupted.");
  cmd->callback([args, out] {
    pab::runner::CompareOptions options;
    options.inputs = args->inputs;
    if (*out) options.out = args->out;
    options.quiet = args->quiet;
    options.figures = !args->no_figures;
    const auto result = pab::runner::compareRuns(options);
    if (result.interrupted) {
      std::fprintf(stderr, "pab compare: interrupted\n");
      pab::cli::exitCode() = 130;
      return;
    }
    std::printf("%s", result.table.c_str());
    if (!args->quiet) std::printf("written: %s\n", result.directory.c_str());
  });
}

pab::cli::CommandRegistration compare_registration{"compare", 50, &addCompareCommand};

}  // namespace
