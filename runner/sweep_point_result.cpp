#include "sweep_point_result.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

namespace pab::runner {

namespace fs = std::filesystem;

namespace {

nlohmann::json readRecord(const fs::path& directory) {
  std::ifstream in(directory / "run.json");
  if (!in) return nlohmann::json();
  return nlohmann::json::parse(in, nullptr, false);
}

// run.json's status, or nullopt when there is none to trust: no file, not
// JSON, an unknown name, or still "running" (the child died mid-run).
std::optional<RunStatus> recordedPointStatus(const nlohmann::json& record) {
  if (!record.is_object() || !record.contains("status") || !record["status"].is_string()) return std::nullopt;
  const std::optional<RunStatus> status = statusFromName(record["status"].get<std::string>());
  if (status == RunStatus::running) return std::nullopt;
  return status;
}

// Without run.json: the exit code says how the run ended. Exit 1 is also a
// run cut short (a lost link), which is not complete.
RunStatus inferredPointStatus(int exit_code, bool complete) {
  switch (exit_code) {
    case 0: return RunStatus::completed;
    case 1: return complete ? RunStatus::expectations_failed : RunStatus::failed;
    case 130: return RunStatus::interrupted;
    default: return RunStatus::failed;
  }
}

}  // namespace

RunResult readPointResult(const fs::path& directory, int exit_code) {
  RunResult run;
  run.directory = directory;
  run.exit_code = exit_code;
  const nlohmann::json record = readRecord(directory);
  // Why it failed or was interrupted, as run.json says (the table shows it).
  if (record.is_object() && record.contains("message") && record["message"].is_string())
    run.message = record["message"].get<std::string>();
  if (!fs::exists(directory / "summary.json")) {  // the child died before its run wrote a summary
    run.status = RunStatus::failed;
    return run;
  }
  RunSummary summary = readSummary(directory);
  run.status = recordedPointStatus(record).value_or(inferredPointStatus(exit_code, summary.complete));
  run.metrics = std::move(summary.metrics);
  run.verdicts = std::move(summary.verdicts);
  return run;
}

}  // namespace pab::runner
