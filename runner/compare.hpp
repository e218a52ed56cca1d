#pragma once
// `pab compare`: runs' metrics side by side, and overlaid figures.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "run_experiment.hpp"

namespace pab::runner {

struct CompareOptions {
  std::vector<std::string> inputs;  // run directories, or experiments to run first
  std::filesystem::path runs_root = "results/runs";
  std::filesystem::path compare_root = "results/compare";
  std::optional<std::filesystem::path> out;
  bool quiet = false;
  bool figures = true;
};

struct CompareResult {
  std::vector<RunSummary> runs;
  std::string table;  // Markdown, also written to <dir>/compare.md
  std::filesystem::path directory;
  bool interrupted = false;  // Ctrl-C in a run it ran first: nothing compared, nothing written
};

// Metric rows x run columns, Markdown, numbers to 6 significant digits.
std::string compareTable(const std::vector<RunSummary>& runs);

// Each run's column label: its experiment's name, and where two runs share
// one (two points of a sweep, two seeds), the name with its directory's.
std::vector<std::string> runLabels(const std::vector<RunSummary>& runs);

CompareResult compareRuns(const CompareOptions& options);

}  // namespace pab::runner
