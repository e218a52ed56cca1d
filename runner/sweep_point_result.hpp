#pragma once
// What a sweep point's child process did, read back from its run directory.

#include <filesystem>

#include "run_experiment.hpp"

namespace pab::runner {

// The point's status, metrics and verdicts. The status is run.json's when it
// records one (the run's own verdict: a run can write a complete summary.json
// and fail afterwards); without it, it is inferred from the exit code and
// summary.json's "complete". No summary.json is a failed point.
RunResult readPointResult(const std::filesystem::path& directory, int exit_code);

}  // namespace pab::runner
