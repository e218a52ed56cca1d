#pragma once
// What `pab run` drives. Two granularities:
//
//  - TickBackend: a robot at the control rate. The ODE simulator and the
//    hardware link implement it; the runner's tick loop is
//        backend.read(sensors); controller.update(sensors, command);
//        backend.write(command); backend.advance();
//    with the same controller code for both. Ground truth is optional (the
//    simulator has it, hardware does not).
//  - StepBackend: a model at the footstep level (the LIP of paper Sec. IV),
//    one call per foot switch. It runs the planner itself, because at this
//    level the planner is the whole controller.
//
// Both report log rows through a LogSink and metrics into a Summary, so the
// run directory, expectations and `pab compare` do not care which ran.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/signals.hpp"

namespace pab::runner {

struct Experiment;

// One column of log.csv: header is "name [unit]".
struct LogColumn {
  std::string name;
  std::string unit;  // SI, "" for dimensionless / flags
  std::string doc;
  // A whole number a double cannot hold (a seed up to 2^63 - 1): the row
  // carries a small offset (seed index k), written as integer_base + k.
  std::optional<std::uint64_t> integer_base = std::nullopt;
};

class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void row(std::span<const double> values) = 0;
};

// Named scalar metrics, in the order the backend reports them.
struct Metrics {
  std::vector<std::pair<std::string, double>> values;
  void set(std::string name, double value);
  const double* find(std::string_view name) const;
};

// Progress and cancellation shared with the runner: the backend ticks `done`
// toward `total` and stops early when `stop` becomes true (Ctrl-C).
struct RunControl {
  std::atomic<bool>* stop = nullptr;
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
  int jobs = 1;  // worker processes a backend may run seeds in (pab run --jobs)
  bool stopRequested() const { return stop && stop->load(std::memory_order_relaxed); }
};

class TickBackend {
 public:
  virtual ~TickBackend() = default;
  virtual double timeStep() const = 0;                   // [s] one control tick
  virtual void read(SensorData& sensors) = 0;            // sensors at the current time
  virtual void write(const JointCommand& command) = 0;   // applied from now on
  virtual void advance() = 0;                            // one tick of the robot
  virtual const GroundTruth* groundTruth() const { return nullptr; }
};

class StepBackend {
 public:
  virtual ~StepBackend() = default;
  virtual std::vector<LogColumn> columns() const = 0;
  // Optional per-tick trace (trace.csv) for figures; empty: none. The runner
  // passes its sink to setTrace() before run().
  virtual std::vector<LogColumn> traceColumns() const { return {}; }
  virtual void setTrace(LogSink* /*trace*/) {}
  // Runs the whole experiment (all seeds), streaming rows to `log`. Returns
  // the metrics; a stopped run returns the metrics of what was done.
  virtual Metrics run(LogSink& log, const RunControl& control) = 0;
  // Why the last run() ended before its steps for a reason other than a stop
  // request (a lost link): the run is then recorded as failed, not complete.
  // Empty when it ran to its end (a fall is an end).
  virtual std::string cutShort() const { return {}; }
};

// The backends this binary knows, by the name experiment files use.
struct BackendInfo {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<StepBackend>(const Experiment&)> make_step;  // null if tick-level
  bool seed_workers = false;  // runs an experiment's seeds in RunControl::jobs processes (pab run --jobs)
};
std::span<const BackendInfo> backends();
const BackendInfo* findBackend(std::string_view name);

}  // namespace pab::runner
