#pragma once
// `pab sweep`: one experiment over a grid of key values. Each grid point is a
// full run directory, as `pab run` writes it; one table holds every point's
// metrics.
//
// Sweep directory (results/sweeps/<name>-sweep-<UTC>/, or --out):
//   sweep.md        the command, the axes and the table of points (also printed)
//   sweep.csv       one row per point: its values, its status, every metric
//   points/NN/      point NN's run directory
//   robots/NN.yaml  point NN's robot file when robot keys vary: `extends` the
//                   experiment's robot and sets the keys, so the point's
//                   experiment.yaml runs again on its own
//   figures/        each table metric over the first axis (sweep_figures.hpp)
// Every point is resolved, and so validated, before anything is written.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "run_experiment.hpp"
#include "sweep_axes.hpp"

namespace pab::runner {

struct SweepOptions {
  std::string name;                     // a named sweep's (sweeps/<name>.yaml); empty for --vary on the command line
  std::string experiment;               // name or path
  std::vector<std::string> overrides;   // --set, applied to every point before its axes
  std::map<std::string, SourceLocation> override_origins;  // of the overrides a sweep file sets
  std::vector<SweepAxis> axes;
  std::vector<std::string> metrics;     // table columns; empty: what the expectations read
  // Where a sweep file gives the experiment and each of its metrics (file
  // empty: the command line's), so an error in them names the file's line.
  SourceLocation experiment_origin;
  std::vector<SourceLocation> metric_origins;  // one per metric, or none (--metrics)
  std::filesystem::path root = "results/sweeps";
  std::optional<std::filesystem::path> out;
  bool quiet = false;    // no per-point progress lines
  bool figures = true;   // the sweep's figures and each point's
  // Processes: each point's seeds in this many when the experiment has
  // several seeds on a backend that runs seeds in workers (sim), otherwise
  // (lip, or one seed) this many points at a time.
  int jobs = 1;
  std::string command_line;
};

struct SweepPoint {
  std::size_t number = 0;           // 1-based, in grid order
  std::vector<std::string> values;  // one per axis
  RunResult run;
};

struct SweepResult {
  std::filesystem::path directory;
  std::vector<SweepPoint> points;  // those that ran, in grid order
  std::string table;               // Markdown, as in sweep.md
  std::vector<std::string> metrics_without_figure;  // no value at any point, so not drawn
  int exit_code = 0;  // 0 every point's expectations held, 1 one failed, 130 interrupted
};

SweepResult runSweep(const SweepOptions& options);

}  // namespace pab::runner
