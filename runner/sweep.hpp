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
// Every point is resolved, and so validated, before anything is written.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "run_experiment.hpp"

namespace pab::runner {

// One swept key and its values, each as YAML flow text ("0.01", "[0.1, 0.1]").
struct SweepAxis {
  std::string key;   // dotted path
  bool robot = false;  // a key of the robot file rather than of the experiment
  std::vector<std::string> values;
  std::string label() const { return robot ? "robot:" + key : key; }
};

// "KEY=[v1, v2, ...]" (a YAML sequence) or "KEY=START:STOP:COUNT" (COUNT >= 2
// evenly spaced numbers, both ends included). Throws InputError (at
// "--vary KEY=..." or "--vary-robot KEY=...") for anything else.
SweepAxis parseSweepAxis(const std::string& assignment, bool robot);

// Every combination of the axes' values, the last axis varying fastest; each
// point holds one value index per axis.
std::vector<std::vector<std::size_t>> sweepGrid(const std::vector<SweepAxis>& axes);

// A robot file that `extends: base_robot` (a robot name or a robot.yaml path)
// and sets `keys` (dotted path, YAML flow value), nested as YAML.
std::string robotVariantYaml(const std::string& base_robot,
                             const std::vector<std::pair<std::string, std::string>>& keys);

// A CSV field: quoted (quotes doubled) when it holds a comma, quote or newline.
std::string csvField(const std::string& text);

struct SweepOptions {
  std::string experiment;               // name or path
  std::vector<std::string> overrides;   // --set, applied to every point before its axes
  std::vector<SweepAxis> axes;
  std::vector<std::string> metrics;     // table columns; empty: what the expectations read
  std::filesystem::path root = "results/sweeps";
  std::optional<std::filesystem::path> out;
  bool quiet = false;    // no per-point progress lines
  bool figures = true;   // the sweep's figures and each point's
  // Processes: each point's seeds in this many when the experiment has
  // several seeds (backend sim), otherwise this many points at a time.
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
  int exit_code = 0;  // 0 every point's expectations held, 1 one failed, 130 interrupted
};

SweepResult runSweep(const SweepOptions& options);

}  // namespace pab::runner
