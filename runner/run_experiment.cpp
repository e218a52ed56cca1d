#include "run_experiment.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>

#include "backends/hardware_config.hpp"
#include "common/input_error.hpp"
#include "common/no_data.hpp"
#include "config/value_codec.hpp"
#include "csv_log.hpp"
#include "experiment_loader.hpp"
#include "figures.hpp"
#include "markdown_table.hpp"
#include "progress.hpp"

namespace pab::runner {

namespace fs = std::filesystem;

namespace {

// The estimator a closed loop's planner and controller see; empty for lip.
std::string estimatorOf(const Experiment& e) {
  if (e.backend == "sim") return std::string(config::enumName(e.sim.estimator).value_or("?"));
  if (e.backend == "hardware") return std::string(config::enumName(e.hardware.estimator).value_or("?"));
  return {};
}

nlohmann::ordered_json summaryJson(const ResolvedExperiment& e, const Metrics& metrics,
                                   const std::vector<Verdict>& verdicts, bool complete, const std::string& note) {
  nlohmann::ordered_json j;
  j["experiment"] = e.name;
  j["description"] = e.config.description;
  j["backend"] = e.config.backend;
  j["robot"] = e.robot.config.name;  // its name, also when the experiment gives its file
  if (const std::string estimator = estimatorOf(e.config); !estimator.empty()) j["estimator"] = estimator;
  if (!note.empty()) j["note"] = note;
  j["seed"] = e.config.seed;
  j["seeds"] = e.config.seeds;
  j["steps"] = e.config.steps;
  j["complete"] = complete;
  nlohmann::ordered_json m = nlohmann::ordered_json::object();
  for (const auto& [name, value] : metrics.values) m[name] = value;
  j["metrics"] = m;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& v : verdicts)
    list.push_back({{"key", v.key}, {"metric", v.metric}, {"relation", v.relation},
                    {"limit", v.limit}, {"value", v.value}, {"passed", v.passed}});
  j["expectations"] = list;
  j["passed"] = complete && allPassed(verdicts);
  return j;
}

}  // namespace

std::string outcomeLine(const Metrics& metrics) {
  const double* seeds = metrics.find("seeds_run");
  const double* rate = metrics.find("survival_rate");
  if (!seeds || !rate || !(*seeds > 0.0) || std::isnan(*rate)) return {};
  const long total = std::lround(*seeds), completed = std::lround(*rate * *seeds);
  if (completed == total) return "outcome: every seed (" + std::to_string(total) + ") completed its steps";
  std::string line = "outcome: " + std::to_string(total - completed) + " of " + std::to_string(total) +
                     " seeds did not complete their steps";
  const double* low = metrics.find("min_fall_step");
  const double* high = metrics.find("max_fall_step");
  if (low && high && *low >= 0.0) {
    line += *low == *high ? ", falling at step " + metricText(*low)
                          : ", falling at steps " + metricText(*low) + "-" + metricText(*high);
    const double* time = metrics.find("first_fall_time");
    if (total == 1 && time && *time >= 0.0) line += " (t = " + metricText(*time) + " s)";
  }
  return line;
}

namespace {

// The run itself, into the directory that holds its inputs and run.json
// ("running"): the logs, summary.json, figures, and run.json's end.
RunResult runInto(const RunDirectory& dir, const ResolvedExperiment& experiment, StepBackend& backend,
                  const RunOptions& options, RunRecord& record) {
  RunResult result;
  result.directory = dir.path();
  const std::vector<LogColumn> log_columns = backend.columns();
  CsvLog log(dir.path() / "log.csv", log_columns);
  std::string columns_md = "# What the logs' columns hold\n\n" + columnsSection("log.csv", log_columns);
  std::optional<CsvLog> trace;
  if (const auto columns = backend.traceColumns(); !columns.empty()) {
    trace.emplace(dir.path() / "trace.csv", columns);
    backend.setTrace(&*trace);
    columns_md += columnsSection("trace.csv", columns);
  }
  dir.writeAtomic("columns.md", columns_md);
  Progress progress(experiment.name, Progress::detect(options.quiet));
  RunControl control{&interruptFlag(), [&](std::uint64_t done, std::uint64_t total) {
                       progress.update(done, total);
                     }};
  control.jobs = options.jobs;
  result.metrics = backend.run(log, control);
  progress.finish();
  log.close();
  if (trace) trace->close();
  // A run cut short (a lost link) is not complete, whatever its metrics say.
  const std::string cut_short = backend.cutShort();
  result.status = interruptFlag().load() ? RunStatus::interrupted
                  : !cut_short.empty()   ? RunStatus::failed
                                         : RunStatus::completed;
  const bool complete = result.status == RunStatus::completed;
  result.verdicts = evaluate(experiment.config.expect, result.metrics);
  if (estimatorOf(experiment.config) == "oracle") result.note = kOracleNote;
  dir.writeJson("summary.json", summaryJson(experiment, result.metrics, result.verdicts, complete, result.note));
  if (complete && options.figures)
    drawRunFigures(dir.path(), log.rows() > 0, result.note.empty() ? "" : " (" + result.note + ")",
                   experiment.config.backend == "hardware");  // its log's base is the robot's estimate
  // Ctrl-C while the figures were drawn (gnuplot, in the same process group,
  // stops too): the log and summary are whole, the figures may not be.
  const bool interrupted_after_run = complete && interruptFlag().load();
  if (interrupted_after_run) result.status = RunStatus::interrupted;
  if (complete && !interrupted_after_run && !allPassed(result.verdicts)) result.status = RunStatus::expectations_failed;
  result.exit_code = result.status == RunStatus::completed ? 0
                     : result.status == RunStatus::interrupted ? 130 : 1;
  record.status = result.status;
  record.end = std::chrono::system_clock::now();
  if (interrupted_after_run)
    record.message = "interrupted (" + interruptSignalName() +
                     ") after the run: log.csv and summary.json are whole, figures may be missing";
  else if (result.status == RunStatus::interrupted)
    record.message = "interrupted (" + interruptSignalName() + "); log.csv holds the steps done";
  else if (result.status == RunStatus::failed)
    record.message = cut_short + "; log.csv holds the " + std::to_string(log.rows()) + " steps done";
  result.message = record.message;
  dir.writeRecord(record);
  return result;
}

}  // namespace

RunResult runExperiment(const RunOptions& options) {
  // Everything that can be wrong with the input fails here, before any file exists.
  std::vector<std::string> overrides = options.overrides;
  if (options.seed) overrides.push_back("seed=" + std::to_string(*options.seed));
  const ResolvedExperiment experiment = resolveExperiment(options.experiment, overrides);
  const BackendInfo* info = findBackend(experiment.config.backend);
  if (!info || !info->make_step)
    throw InputError(experiment.origins.contains("backend") ? experiment.origins.at("backend") : SourceLocation{},
                     "backend '" + experiment.config.backend + "' cannot run experiments yet");
  if (experiment.config.backend == "hardware") requireResolvableHost(experiment.config, experiment.origins);
  std::unique_ptr<StepBackend> backend = info->make_step(experiment.config);

  // From here to the last record a Ctrl-C, SIGTERM or SIGHUP is taken, not
  // fatal: the figures and the records after the run end as an interrupted
  // run does, and the backend unwinds (backend hardware says goodbye).
  InterruptScope interrupt;
  RunRecord record;
  record.experiment = options.experiment;
  record.seed = experiment.config.seed;
  record.command_line = options.command_line;
  record.start = std::chrono::system_clock::now();
  const RunDirectory dir = RunDirectory::create(options.root, experiment.name, experiment.config.seed,
                                                record.start, options.out);
  // The directory re-runs as itself (`pab run DIR/experiment.yaml`), not as
  // whatever the robot's name or file holds later: its experiment names the
  // robot file beside it, and that file the URDF beside it.
  ResolvedExperiment recorded = experiment;
  recorded.config.robot = "robot.yaml";
  // Under its own name, which no record of the directory ends in (else as robot.urdf).
  const std::string urdf = std::filesystem::path(experiment.robot.config.urdf).filename().string();
  recorded.robot.config.urdf = urdf.ends_with(".urdf") ? urdf : "robot.urdf";
  try {
    dir.writeAtomic("experiment.yaml", showExperiment(recorded));
    dir.writeAtomic("robot.yaml", showRobot(recorded));
    dir.writeAtomic(recorded.robot.config.urdf, experiment.robot.urdf_text);
    dir.writeRecord(record);
  } catch (...) {
    std::error_code ignored;  // nothing ran yet: leave no half-made directory
    fs::remove_all(dir.path(), ignored);
    throw;
  }
  try {
    return runInto(dir, experiment, *backend, options, record);
  } catch (const std::exception& e) {
    // A write that failed (a full disk): run.json must not keep saying "running".
    record.status = RunStatus::failed;
    record.end = std::chrono::system_clock::now();
    record.message = e.what();
    dir.writeRecordBestEffort(record);
    throw;
  }
}

namespace {

// summary.json as runExperiment writes it; anything else (a hand-edited or
// foreign file) is bad input at the file, never a raw JSON library error.
void requireShape(bool ok, const fs::path& path, const std::string& what) {
  if (!ok) throw InputError({path.string(), 0, 0}, "not a run summary: " + what);
}

Verdict verdictOf(const nlohmann::ordered_json& e, const fs::path& path, std::size_t i) {
  const std::string at = "expectations[" + std::to_string(i) + "]";
  requireShape(e.is_object(), path, at + " is not an object");
  const auto text = [&](const char* key) {
    requireShape(!e.contains(key) || e[key].is_string(), path, at + "." + key + " is not a string");
    return e.value(key, std::string());
  };
  const auto number = [&](const char* key) {
    requireShape(!e.contains(key) || e[key].is_number() || e[key].is_null(), path,
                 at + "." + key + " is not a number or null");
    return e.contains(key) && e[key].is_number() ? e[key].get<double>() : kNoData;
  };
  requireShape(!e.contains("passed") || e["passed"].is_boolean(), path, at + ".passed is not true or false");
  return {text("key"), text("metric"), text("relation"), number("limit"), number("value"), e.value("passed", false)};
}

}  // namespace

RunSummary readSummary(const fs::path& directory) {
  const fs::path path = directory / "summary.json";
  std::ifstream in(path);
  if (!in) throw InputError({directory.string(), 0, 0}, "not a run directory (no summary.json)");
  nlohmann::ordered_json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError({path.string(), 0, 0}, std::string("unreadable summary: ") + e.what());
  }
  requireShape(j.is_object(), path, "it is not a JSON object");
  requireShape(!j.contains("experiment") || j["experiment"].is_string(), path, "\"experiment\" is not a string");
  for (const char* flag : {"passed", "complete"})
    requireShape(!j.contains(flag) || j[flag].is_boolean(), path, std::string("\"") + flag + "\" is not true or false");
  requireShape(!j.contains("metrics") || j["metrics"].is_object(), path, "\"metrics\" is not an object");
  requireShape(!j.contains("expectations") || j["expectations"].is_array(), path, "\"expectations\" is not a list");
  RunSummary s;
  s.directory = directory;
  s.experiment = j.value("experiment", directory.filename().string());
  s.passed = j.value("passed", false);
  s.complete = j.value("complete", false);
  if (j.contains("metrics"))
    for (const auto& [name, value] : j["metrics"].items())
      if (value.is_number() || value.is_null())  // NaN is written as null
        s.metrics.set(name, value.is_number() ? value.get<double>() : kNoData);
  if (j.contains("expectations"))
    for (std::size_t i = 0; i < j["expectations"].size(); ++i) s.verdicts.push_back(verdictOf(j["expectations"][i], path, i));
  return s;
}

}  // namespace pab::runner
