#include "sweep.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <functional>
#include <map>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "common/input_error.hpp"
#include "config/did_you_mean.hpp"
#include "config/yaml_writer.hpp"
#include "experiment_loader.hpp"
#include "sweep_figures.hpp"
#include "sweep_point_result.hpp"
#include "sweep_tables.hpp"

namespace pab::runner {

namespace fs = std::filesystem;

namespace {

std::string pointName(std::size_t index, std::size_t count) {
  const std::size_t width = std::max<std::size_t>(2, std::to_string(count).size());
  std::string name = std::to_string(index + 1);
  return std::string(width - std::min(width, name.size()), '0') + name;
}

std::string describePoint(const std::vector<SweepAxis>& axes, const std::vector<std::string>& values) {
  std::string out;
  for (std::size_t a = 0; a < axes.size(); ++a) out += (a ? ", " : "") + axes[a].label() + "=" + values[a];
  return out;
}

// One grid point, resolved: what `pab run` needs to run it.
struct PlannedPoint {
  std::vector<std::string> values;
  std::vector<std::string> overrides;  // --set for the point's run
  std::string robot_yaml;              // its robot file; "" when no robot key varies
};

// The point's overrides with its robot file at `robot_path` (if it has one).
std::vector<std::string> withRobot(const PlannedPoint& point, const fs::path& robot_path) {
  std::vector<std::string> overrides = point.overrides;
  if (!point.robot_yaml.empty()) overrides.push_back("robot=" + robot_path.string());
  return overrides;
}

// A directory that exists for the scope only (validation of robot variants).
class ScratchDirectory {
 public:
  ScratchDirectory() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("pab-sweep-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The point's experiment. An error in a swept value or a --set names where
// it was given (the sweep file's line, or --vary), not the --set it becomes.
ResolvedExperiment resolveSweptExperiment(const SweepOptions& options, const std::vector<std::string>& overrides,
                                          const std::vector<const SweepAxis*>& axis_of_override) {
  try {
    return resolveExperiment(options.experiment, overrides);
  } catch (const InputError& e) {
    // One --set layer's errors all come from it (one reader per layer).
    const std::string& file = e.where().file;
    // The experiment a sweep file names is unknown or missing: at its line.
    const bool experiment_itself = file == "<command line>" || (file == options.experiment && e.where().line == 0);
    if (experiment_itself && !options.experiment_origin.file.empty())
      throw e.relocatedTo(options.experiment_origin,
                          file == options.experiment ? "experiment " + options.experiment + ": " : "experiment: ");
    for (std::size_t i = 0; i < overrides.size(); ++i) {
      if (file != "--set " + overrides[i]) continue;
      if (i < options.overrides.size()) {
        const auto origin = options.override_origins.find(overrides[i]);
        if (origin != options.override_origins.end()) throw e.relocatedTo(origin->second, "set " + overrides[i] + ": ");
        break;
      }
      const SweepAxis* axis = axis_of_override[i - options.overrides.size()];
      if (!axis->origin.file.empty()) throw e.relocatedTo(axis->origin, "vary " + overrides[i] + ": ");
      throw e.relocatedTo({"--vary " + overrides[i], 0, 0}, "");
    }
    throw;
  }
}

// The metric names the experiment's backend reports, from a one-step run
// that writes nothing.
std::vector<std::string> reportedMetrics(const ResolvedExperiment& experiment) {
  struct NullSink final : LogSink {
    void row(std::span<const double>) override {}
  } sink;
  Experiment probe = experiment.config;
  probe.steps = 1;
  probe.seeds = 1;
  probe.log.seeds = 0;
  probe.log.trace_every = 0;
  const std::unique_ptr<StepBackend> backend = findBackend(probe.backend)->make_step(probe);
  std::vector<std::string> names;
  for (const auto& [name, value] : backend->run(sink, RunControl{}).values) names.push_back(name);
  return names;
}

// Table columns: the metrics asked for, else those the expectations read
// (and the survival rate), else every metric.
std::vector<std::string> tableMetrics(const SweepOptions& options, const std::vector<SweepPoint>& points) {
  if (!options.metrics.empty()) return options.metrics;
  std::vector<std::string> names;
  const auto add = [&](const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const SweepPoint& p : points)
    for (const Verdict& v : p.run.verdicts) add(v.metric);
  for (const SweepPoint& p : points)
    if (p.run.metrics.find("survival_rate")) add("survival_rate");
  if (names.empty())
    for (const SweepPoint& p : points)
      for (const auto& [name, value] : p.run.metrics.values) add(name);
  return names;
}

// Runs the points `workers` at a time, each in a forked child that runs it as
// `pab run` would (the simulator keeps no state between runs, so a fork is
// a clean start). On an interrupt no further point starts and the running
// children are passed the signal, once: a Ctrl-C at a terminal reaches them
// with us (one process group), a SIGTERM or SIGHUP to our pid alone (kill,
// timeout, a harness) does not. They stop as `pab run` does and are waited for.
void runInParallel(const std::vector<RunOptions>& runs, int workers, std::vector<std::optional<RunResult>>& done,
                   const std::function<void(std::size_t, const RunResult&, double)>& report) {
  InterruptScope interrupt;
  struct Running {
    std::size_t point;
    std::chrono::steady_clock::time_point start;
  };
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  bool stop_forwarded = false;
  while (true) {
    if (interruptFlag().load() && !stop_forwarded) {
      for (const auto& [pid, point] : running) ::kill(pid, interruptSignal());
      stop_forwarded = true;
    }
    while (!interruptFlag().load() && next < runs.size() && static_cast<int>(running.size()) < workers) {
      std::fflush(nullptr);  // nothing buffered is written twice
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error("sweep: fork failed");
      if (pid == 0) {
        // The child owns point `next` only: every way out is _exit.
        int code = 3;
        try {
          code = runExperiment(runs[next]).exit_code;
        } catch (const std::exception& e) {
          std::fprintf(stderr, "pab: sweep point %zu: %s\n", next + 1, e.what());
        }
        std::fflush(nullptr);
        ::_exit(code);
      }
      running[pid] = {next++, std::chrono::steady_clock::now()};
    }
    if (running.empty()) break;
    // Not a blocking wait: a signal landing between the check above and the
    // wait would otherwise go unforwarded until a point ends by itself.
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("sweep: waitpid failed");
    }
    if (pid == 0) {  // none ended yet: look again in 20 ms (an interrupt cuts the sleep short)
      const timespec pause{0, 20'000'000};
      ::nanosleep(&pause, nullptr);
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    done[r.point] = readPointResult(*runs[r.point].out, code);
    report(r.point, *done[r.point],
           std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count());
  }
}

// An experiment's values other than its robot's name (a robot variant names
// its scratch file), as YAML.
std::string valuesBesidesTheRobot(Experiment experiment) {
  experiment.robot.clear();
  return config::toYaml(experiment, false);
}

// Backend lip reads a robot file only through the experiment's defaults
// (planner, lip.step_period): each --vary-robot axis must change them, between
// two points that differ in that axis alone (and the keys that move with it),
// or, for an axis of one value, against the experiment's own robot.
// `values[i]` is point i's valuesBesidesTheRobot, `base[i]` the same without
// its robot variant.
void requireRobotAxesReachTheLip(const std::vector<SweepAxis>& axes, const std::vector<std::vector<std::size_t>>& grid,
                                 const std::vector<std::string>& values, const std::vector<std::string>& base) {
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (!axes[a].robot) continue;
    bool matters = false;
    for (std::size_t i = 0; i < grid.size() && !matters; ++i) {
      if (axes[a].values.size() == 1) matters = values[i] != base[i];
      for (std::size_t j = i + 1; j < grid.size() && !matters; ++j) {
        bool only_a = grid[i][a] != grid[j][a];  // a, and the keys that move with it
        for (std::size_t b = 0; b < axes.size() && only_a; ++b)
          only_a = axes[b].group == axes[a].group || grid[i][b] == grid[j][b];
        matters = only_a && values[i] != values[j];
      }
    }
    if (matters) continue;
    const SweepAxis& axis = axes[a];
    throw InputError(axis.origin.file.empty() ? SourceLocation{"--vary-robot " + axis.key, 0, 0} : axis.origin,
                     "backend lip reads a robot file only for the experiment's planner and lip.step_period defaults, "
                     "and no value of " + axis.key + " changes them: the sweep would run the same LIP for each");
  }
}

// Whether `value` (YAML flow text) is a mapping that names dotted `path`
// inside it (the path of a key below the one the value is given for).
bool namesKey(const std::string& value, const std::string& path) {
  try {
    return mappingNames(YAML::Load(value), path);
  } catch (const YAML::Exception&) {
    return false;  // not YAML: resolving the point says so, at its origin
  }
}

// A key both set for every point and swept: the axis would silently win. The
// same for a set mapping that names the swept key inside it (`--set
// noise={eta_max: 0.05}` with noise.eta_max swept), or a swept mapping that
// names the set key (the layers merge, so a mapping that names neither is
// fine: `--set noise={distribution: extreme}` with noise.eta_max swept).
void requireSetKeysNotSwept(const SweepOptions& options) {
  for (const std::string& set : options.overrides) {
    const std::size_t eq = set.find('=');
    const std::string key = set.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : set.substr(eq + 1);
    for (const SweepAxis& axis : options.axes) {
      if (axis.robot) continue;
      const bool same = axis.key == key;
      const bool set_holds_it = keyBelow(axis.key, key) && namesKey(value, axis.key.substr(key.size() + 1));
      bool swept_holds_it = false;
      if (keyBelow(key, axis.key))
        for (const std::string& v : axis.values) swept_holds_it = swept_holds_it || namesKey(v, key.substr(axis.key.size() + 1));
      if (!same && !set_holds_it && !swept_holds_it) continue;
      const auto origin = options.override_origins.find(set);
      const SourceLocation where =
          origin != options.override_origins.end() ? origin->second : SourceLocation{"--set " + set, 0, 0};
      const std::string swept_at = axis.origin.file.empty()
                                       ? "--vary"
                                       : "vary at " + axis.origin.file + ":" + std::to_string(axis.origin.line);
      const std::string what = same ? "'" + key + "' is both set and swept"
                               : set_holds_it
                                   ? "'" + axis.key + "' is both set (in '" + key + "') and swept"
                                   : "'" + key + "' is both set and swept (in '" + axis.key + "')";
      throw InputError(where, what + " (" + swept_at + "): every point would take the swept value; drop one of them");
    }
  }
}

// The grid's points, each resolved as the run it will be.
struct SweepPlan {
  std::vector<PlannedPoint> points;
  std::string experiment_name;
  // -j runs each point's seeds in that many processes when the first point
  // has several seeds and its backend runs seeds in workers (sim), otherwise
  // that many points at a time (lip: its seeds are one process's).
  bool seeds_in_workers = false;
};

// Every point resolved, and so validated, before anything is written. Robot
// variants are resolved from a scratch directory; an error in one names its
// --vary-robot.
SweepPlan planSweep(const SweepOptions& options) {
  if (options.axes.empty()) {
    if (!options.experiment_origin.file.empty())
      throw InputError({options.experiment_origin.file, 0, 0},
                       "nothing to sweep: the sweep file has no vary: or vary_robot: (or give --vary)");
    throw InputError({"sweep", 0, 0}, "nothing to sweep: give --vary or --vary-robot");
  }
  for (std::size_t a = 0; a < options.axes.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (options.axes[a].label() == options.axes[b].label()) {
        // At the second axis, wherever each came from (a sweep file's line, or the command line).
        const SweepAxis& axis = options.axes[a];
        const SweepAxis& first = options.axes[b];
        const std::string option = axis.robot ? "--vary-robot" : "--vary";
        const std::string first_at = first.origin.file.empty()
                                         ? option
                                         : first.origin.file + ":" + std::to_string(first.origin.line) + ":" +
                                               std::to_string(first.origin.column);
        throw InputError(axis.origin.file.empty() ? SourceLocation{option, 0, 0} : axis.origin,
                         "'" + axis.key + "' is swept twice (first by " + first_at + ")");
      }
  requireSetKeysNotSwept(options);
  // A metric named twice would be two equal columns: refused, as a key swept twice is.
  for (std::size_t i = 0; i < options.metrics.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (options.metrics[i] == options.metrics[j]) {
        const bool in_file = i < options.metric_origins.size();
        throw InputError(in_file ? options.metric_origins[i] : SourceLocation{"--metrics", 0, 0},
                         "metric '" + options.metrics[i] + "' is named twice");
      }

  const std::vector<std::vector<std::size_t>> grid = sweepGrid(options.axes);
  SweepPlan plan;
  std::optional<std::vector<std::string>> metric_names;
  bool lip = false;  // some point runs backend lip
  std::vector<std::string> values, base;  // per point: valuesBesidesTheRobot, with and without its robot variant
  {
    ScratchDirectory scratch;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      PlannedPoint point;
      point.overrides = options.overrides;
      std::vector<std::pair<std::string, std::string>> robot_keys;
      std::vector<const SweepAxis*> axis_of_override;
      const SweepAxis* first_robot_axis = nullptr;
      for (std::size_t a = 0; a < options.axes.size(); ++a) {
        const SweepAxis& axis = options.axes[a];
        point.values.push_back(axis.values[grid[i][a]]);
        if (axis.robot) {
          robot_keys.emplace_back(axis.key, point.values.back());
          if (!first_robot_axis) first_robot_axis = &axis;
        } else {
          point.overrides.push_back(axis.key + "=" + point.values.back());
          axis_of_override.push_back(&axis);
        }
      }
      ResolvedExperiment resolved = resolveSweptExperiment(options, point.overrides, axis_of_override);
      base.push_back(valuesBesidesTheRobot(resolved.config));
      if (resolved.config.backend == "hardware")
        throw InputError({options.experiment, 0, 0}, "backend hardware runs one experiment at a time (a robot to "
                                                     "reset between points); sweep backends lip and sim");
      if (!robot_keys.empty()) {
        point.robot_yaml = robotVariantYaml(resolved.config.robot, robot_keys);
        const fs::path file = scratch.path() / (pointName(i, grid.size()) + ".yaml");
        writeFileAtomic(file, point.robot_yaml);
        try {
          resolved = resolveExperiment(options.experiment, withRobot(point, file));
        } catch (const InputError& e) {
          if (e.where().file != file.string()) throw;
          std::string axes;
          for (const auto& [key, value] : robot_keys) axes += (axes.empty() ? "" : " ") + key + "=" + value;
          // Every error of the point's robot file, at the axes that wrote it.
          const bool in_file = !first_robot_axis->origin.file.empty();
          const SourceLocation to = in_file ? first_robot_axis->origin : SourceLocation{"--vary-robot " + axes, 0, 0};
          const std::string prefix = in_file ? "vary_robot " + axes + ": " : "";
          throw e.relocatedTo(to, prefix);
        }
      }
      values.push_back(valuesBesidesTheRobot(resolved.config));
      lip = lip || resolved.config.backend == "lip";
      plan.experiment_name = resolved.name;
      if (i == 0) {
        const BackendInfo* backend = findBackend(resolved.config.backend);
        plan.seeds_in_workers = resolved.config.seeds > 1 && backend && backend->seed_workers;
      }
      if (i == 0 && !options.metrics.empty()) metric_names = reportedMetrics(resolved);
      plan.points.push_back(std::move(point));
    }
  }
  if (lip) requireRobotAxesReachTheLip(options.axes, grid, values, base);
  if (metric_names)
    for (std::size_t i = 0; i < options.metrics.size(); ++i) {
      const std::string& name = options.metrics[i];
      if (std::find(metric_names->begin(), metric_names->end(), name) != metric_names->end()) continue;
      const auto match = config::closestMatch(name, *metric_names);
      const bool in_file = i < options.metric_origins.size();
      throw InputError(in_file ? options.metric_origins[i] : SourceLocation{"--metrics", 0, 0},
                       "unknown metric '" + name + "'" + (match ? " (did you mean '" + *match + "'?)" : "") +
                           "; this experiment reports: " + config::joinNames(*metric_names));
    }
  return plan;
}

// sweep.md above its table: the command, the axes, where the points are.
std::string sweepMarkdown(const SweepOptions& options, const SweepPlan& plan, std::size_t points_run) {
  const std::string title = options.name.empty() ? plan.experiment_name
                                                 : options.name + " (experiment " + plan.experiment_name + ")";
  std::string md = "# pab sweep " + title + "\n\n`" + options.command_line + "`\n\n";
  for (const SweepAxis& axis : options.axes) {
    md += "- " + axis.label() + ":";
    for (const std::string& v : axis.values) md += " " + v;
    md += "\n";
  }
  md += "\nPoint NN's run is in points/NN/";
  md += std::any_of(plan.points.begin(), plan.points.end(), [](const PlannedPoint& p) { return !p.robot_yaml.empty(); })
            ? ", its robot file in robots/NN.yaml.\n\n"
            : ".\n\n";
  if (points_run < plan.points.size())
    md += "Interrupted: " + std::to_string(points_run) + " of " + std::to_string(plan.points.size()) +
          " points started (one stopped mid-run says interrupted in the table); the others did not run.\n\n";
  return md;
}

}  // namespace

SweepResult runSweep(const SweepOptions& options) {
  const SweepPlan plan = planSweep(options);
  const std::vector<PlannedPoint>& planned = plan.points;
  const std::string& experiment_name = plan.experiment_name;

  // A Ctrl-C from here on stops the sweep after (or inside) the point it
  // lands in; the tables are written for the points done.
  InterruptScope interrupt;
  const RunDirectory dir = RunDirectory::createNamed(
      options.root, experiment_name + "-sweep-" + utcStamp(std::chrono::system_clock::now()), options.out);
  SweepResult result;
  result.directory = dir.path();
  const int point_workers = plan.seeds_in_workers ? 1 : options.jobs;
  std::vector<RunOptions> runs;
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const PlannedPoint& point = planned[i];
    const std::string name = pointName(i, planned.size());
    const fs::path robot_file = fs::absolute(dir.path() / "robots" / (name + ".yaml"));
    if (!point.robot_yaml.empty()) {
      fs::create_directories(robot_file.parent_path());
      writeFileAtomic(robot_file, point.robot_yaml);
    }
    RunOptions run;
    run.experiment = options.experiment;
    run.overrides = withRobot(point, robot_file);
    run.out = dir.path() / "points" / name;
    run.quiet = true;
    run.figures = options.figures;
    run.jobs = plan.seeds_in_workers ? options.jobs : 1;
    run.command_line = "pab run " + options.experiment;
    for (const std::string& o : run.overrides) run.command_line += " --set '" + o + "'";
    runs.push_back(std::move(run));
  }
  // One line per finished point, with what is left at the pace so far.
  const auto sweep_start = std::chrono::steady_clock::now();
  std::size_t finished = 0;
  const auto report = [&](std::size_t i, const RunResult& run, double seconds) {
    ++finished;
    if (options.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - sweep_start).count();
    const double left = elapsed / static_cast<double>(finished) * static_cast<double>(planned.size() - finished);
    std::fprintf(stderr, "sweep [%zu/%zu] %s: %s (%.1f s; about %.0f s left)\n", i + 1, planned.size(),
                 describePoint(options.axes, planned[i].values).c_str(), std::string(statusName(run.status)).c_str(),
                 seconds, left);
  };
  std::vector<std::optional<RunResult>> done(planned.size());
  if (point_workers > 1) {
    runInParallel(runs, point_workers, done, report);
  } else {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const auto start = std::chrono::steady_clock::now();
      // A point that throws is a failed point, as a child of runInParallel
      // that throws is: the sweep goes on and its tables are written. (Bad
      // input never gets here: planSweep resolved every point.)
      try {
        done[i] = runExperiment(runs[i]);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "pab: sweep point %zu: %s\n", i + 1, e.what());
        done[i] = readPointResult(*runs[i].out, 3);
        done[i]->message = e.what();
      }
      report(i, *done[i], std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (done[i]->status == RunStatus::interrupted || interruptFlag().load()) break;
    }
  }
  const bool interrupted = interruptFlag().load();
  std::vector<std::string> point_dirs;
  for (std::size_t i = 0; i < done.size(); ++i) {
    if (!done[i]) continue;
    point_dirs.push_back(fs::relative(done[i]->directory, dir.path()).string());
    result.points.push_back({i + 1, planned[i].values, std::move(*done[i])});
  }

  const std::vector<std::string> metrics = tableMetrics(options, result.points);
  result.table = sweepTable(options.axes, result.points, metrics);
  const std::string md = sweepMarkdown(options, plan, result.points.size());
  dir.writeAtomic("sweep.md", md + result.table);
  dir.writeAtomic("sweep.csv", sweepCsv(options.axes, result.points, point_dirs));
  if (options.figures && !interrupted && !interruptFlag().load())
    result.metrics_without_figure = drawSweepFigures(dir.path(), options.axes, result.points, metrics);

  result.exit_code = interrupted || interruptFlag().load() ? 130 : 0;
  for (const SweepPoint& p : result.points) {
    if (p.run.status == RunStatus::interrupted) result.exit_code = 130;
    if ((p.run.exit_code == 1 || p.run.status == RunStatus::failed) && result.exit_code == 0) result.exit_code = 1;
  }
  return result;
}

}  // namespace pab::runner
