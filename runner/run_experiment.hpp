#pragma once
// `pab run` as a function: resolve, create the run directory, run the
// backend, write the results, evaluate the expectations.
//
// Run directory contents:
//   experiment.yaml  the fully resolved experiment (`pab show` output)
//   log.csv          per-step rows; header "name [unit]" (see experiments/README.md)
//   summary.json     metrics and expectation verdicts; no times, so the same
//                    experiment and seed give the same bytes
//   run.json         version, build type, start and end time, status, exit code
//   figures/         PNGs drawn by gnuplot from log.csv
// Every input problem is raised before the directory exists.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "backend.hpp"
#include "expectations.hpp"
#include "interrupt_scope.hpp"
#include "run_directory.hpp"

namespace pab::runner {

struct RunOptions {
  std::string experiment;               // name or path
  std::vector<std::string> overrides;   // --set key=value, in order
  std::optional<std::uint64_t> seed;    // --seed, applied after the overrides
  std::optional<std::filesystem::path> out;  // --out
  std::filesystem::path root = "results/runs";
  bool quiet = false;
  bool figures = true;
  int jobs = 1;  // worker processes for the seeds (backend sim)
  std::string command_line;
};

struct RunResult {
  std::filesystem::path directory;
  RunStatus status = RunStatus::running;
  int exit_code = 0;  // 0 passed, 1 an expectation failed or the run failed, 130 interrupted (SIGINT, SIGTERM or SIGHUP)
  std::string message;  // run.json's: why it failed or was interrupted, "" otherwise
  Metrics metrics;
  std::vector<Verdict> verdicts;
  std::string note;  // non-empty for an oracle run: kOracleNote
};

// Every output of a run on the oracle estimator (the simulator's true base
// state) says so: summary.json's "note", the figures' titles, the terminal.
inline constexpr const char* kOracleNote =
    "oracle estimator: the true base state on the encoders' joint angles, for tests and ablations only";

RunResult runExperiment(const RunOptions& options);

// One line for the terminal on how the seeds ended, from the metrics
// (seeds_run, survival_rate and, backend sim, the fall steps): "outcome: 1 of
// 1 seeds did not complete their steps, falling at step 4 (t = 5.41 s)".
// Empty when the metrics do not say.
std::string outcomeLine(const Metrics& metrics);

// Summary of a finished run directory, for `pab compare` and `pab sweep`.
struct RunSummary {
  std::filesystem::path directory;
  std::string experiment;
  Metrics metrics;
  std::vector<Verdict> verdicts;
  bool passed = false;
  bool complete = false;
};
// Throws InputError if `directory` holds no readable summary.json.
RunSummary readSummary(const std::filesystem::path& directory);

}  // namespace pab::runner
