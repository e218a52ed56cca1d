#include "compare.hpp"

#include <algorithm>
#include <cstdio>

#include "experiment_loader.hpp"
#include "figures.hpp"
#include "markdown_table.hpp"
#include "run_directory.hpp"

namespace pab::runner {

namespace fs = std::filesystem;

std::vector<std::string> runLabels(const std::vector<RunSummary>& runs) {
  std::vector<std::string> labels;
  for (const auto& run : runs) {
    const bool shared = std::count_if(runs.begin(), runs.end(), [&](const RunSummary& other) {
                          return other.experiment == run.experiment;
                        }) > 1;
    fs::path dir = run.directory;
    if (dir.filename().empty()) dir = dir.parent_path();  // given as "points/01/"
    labels.push_back(shared ? run.experiment + " (" + dir.filename().string() + ")" : run.experiment);
  }
  return labels;
}

std::string compareTable(const std::vector<RunSummary>& runs) {
  std::vector<std::string> metrics;
  for (const auto& run : runs)
    for (const auto& [name, value] : run.metrics.values)
      if (std::find(metrics.begin(), metrics.end(), name) == metrics.end()) metrics.push_back(name);

  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> header{"metric"};
  for (const auto& label : runLabels(runs)) header.push_back(label);
  cells.push_back(header);
  for (const auto& name : metrics) {
    std::vector<std::string> row{name};
    for (const auto& run : runs) {
      const double* v = run.metrics.find(name);
      row.push_back(v ? metricText(*v) : "-");
    }
    cells.push_back(row);
  }
  std::vector<std::string> passed{"expectations"};
  for (const auto& run : runs) passed.push_back(!run.complete ? "incomplete" : run.passed ? "pass" : "FAIL");
  cells.push_back(passed);
  return markdownTable(cells);
}

CompareResult compareRuns(const CompareOptions& options) {
  // Inputs that are neither run directories nor valid experiments fail before
  // anything runs: resolve every experiment first.
  std::vector<bool> is_run;
  for (const auto& input : options.inputs) {
    const bool run_dir = fs::is_directory(input) && fs::exists(fs::path(input) / "summary.json");
    is_run.push_back(run_dir);
    if (run_dir) continue;
    if (fs::is_directory(input))
      throw InputError({input, 0, 0}, fs::exists(fs::path(input) / "sweep.csv")
                                          ? "a sweep directory: compare its run directories, points/NN"
                                          : "not a run directory (no summary.json)");
    if (input.find('/') != std::string::npos && !fs::exists(input))
      throw InputError({input, 0, 0}, "no such run directory or experiment file");
    (void)resolveExperiment(input);
  }
  // Nor may the output directory stand in the way after the runs.
  RunDirectory::requireFree(options.out);
  CompareResult result;
  for (std::size_t i = 0; i < options.inputs.size(); ++i) {
    fs::path dir = options.inputs[i];
    if (!is_run[i]) {
      RunOptions run;
      run.experiment = options.inputs[i];
      run.root = options.runs_root;
      run.quiet = options.quiet;
      run.figures = options.figures;
      run.command_line = "pab compare (run " + options.inputs[i] + ")";
      const RunResult ran = runExperiment(run);
      if (ran.status == RunStatus::interrupted) {
        result.interrupted = true;
        return result;
      }
      dir = ran.directory;
      if (!options.quiet) std::fprintf(stderr, "ran %s: %s\n", options.inputs[i].c_str(), dir.c_str());
    }
    result.runs.push_back(readSummary(dir));
  }
  result.table = compareTable(result.runs);
  const std::vector<std::string> labels = runLabels(result.runs);

  std::string base = "compare";
  for (const auto& run : result.runs) base += "-" + run.experiment;
  base += "-" + utcStamp(std::chrono::system_clock::now());
  const RunDirectory out = RunDirectory::createNamed(options.compare_root, base, options.out);
  result.directory = out.path();
  std::string md = "# pab compare\n\nRuns:\n\n";
  for (const auto& run : result.runs) md += "- " + run.experiment + ": `" + run.directory.string() + "`\n";
  out.writeAtomic("compare.md", md + "\n" + result.table);
  if (options.figures) {
    std::vector<fs::path> dirs;
    for (const auto& run : result.runs) dirs.push_back(run.directory);
    drawCompareFigures(dirs, labels, out.path() / "figures");
  }
  return result;
}

}  // namespace pab::runner
