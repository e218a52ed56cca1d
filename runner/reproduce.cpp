#include "reproduce.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/input_error.hpp"
#include "common/no_data.hpp"
#include "control/walking_state_machine.hpp"
#include "experiment_loader.hpp"
#include "fig7b_window.hpp"
#include "figures.hpp"
#include "landing_analysis.hpp"
#include "run_directory.hpp"
#include "robot_config.hpp"
#include "run_experiment.hpp"
#include "sweep_tables.hpp"
#include "config/yaml_reader.hpp"

extern char** environ;

namespace pab::runner {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// Longest first, so two jobs finish together. `args` follow the binary. A
// run with seeds splits them over `workers` processes as well (pab run
// --jobs), so the 20-seed runs do not hold one core while the other idles.
struct Job {
  std::string name;
  std::vector<std::string> args;
};

std::vector<Job> jobs(const fs::path& runs, int workers, bool figures) {
  auto run = [&](const char* name) {
    return Job{name, {"run", name, "--out", (runs / name).string(), "--quiet", "--jobs", std::to_string(workers)}};
  };
  // Eq. 30 as the sufficient condition Sec. IV-B states (sweeps/eq30-sufficiency.yaml).
  Job sufficiency{"sufficiency", {"sweep", "eq30-sufficiency", "--out", (runs / "sufficiency").string(), "--quiet"}};
  if (!figures) sufficiency.args.emplace_back("--no-figures");
  return {run("case2-seeds"), run("mercury-oracle"), run("case1-seeds"), run("case2"),
          run("kinematics-adjust"), run("atlas-oracle"), run("valkyrie-oracle"), run("mocap-no-adjust"), run("case1"),
          run("lip-case2"), run("lip-case1"), run("lip-case2-run"),
          Job{"uncertainty", {"analyze", "uncertainty", "--out", (runs / "uncertainty").string()}},
          sufficiency};
}

// What each asserted expectation means in the paper's words.
struct ClaimText {
  const char* claim;
  const char* paper;
};
const std::map<std::string, ClaimText>& claimTexts() {
  static const std::map<std::string, ClaimText> texts{
      {"case1:expect.max_survival_rate", {"case 1 falls (kinematics only, no Eq. 31)", "falls"}},
      {"case1:expect.min_fall_step", {"case 1 falls at step, at least", "after 6 steps"}},
      {"case1:expect.max_fall_step", {"case 1 falls at step, at most", "after 6 steps"}},
      {"case1:expect.min_peak_lateral_velocity",
       {"case 1 peak lateral velocity through its completed steps, before the fall (issue's band >= 0.3) [m/s]",
        "over 0.5"}},
      {"case1:expect.min_lateral_estimation_error",
       {"case 1 lateral estimation error through its completed steps, not the fall (issue's band >= 0.03) [m]",
        "over 0.05, up to 0.1"}},
      {"case1:expect.min_median_landing_error_within_reach",
       {"case 1 median landing error of the steps within reach (before the first step planned beyond it), at "
        "least [m]",
        "0.045 without Eq. 31"}},
      {"case1-seeds:expect.min_median_seed_landing_error_within_reach",
       {"case 1 over 20 seeds: the median seed's median landing error of the steps within reach, at least [m]",
        "0.045 without Eq. 31"}},
      {"case1-seeds:expect.max_median_seed_landing_error_within_reach",
       {"case 1 over 20 seeds: the median seed's median landing error of the steps within reach, at most [m]",
        "0.045 without Eq. 31"}},
      {"case1:expect.ball_inside_feasible", {"analysis fed with case 1's errors: ball inside the feasible set", "no"}},
      {"case2:expect.min_steps", {"case 2 steps without a fall (MoCap fusion, Eq. 31)", "50-step run"}},
      {"case2:expect.max_median_landing_error", {"case 2 median landing error [m]", "nominally < 0.015"}},
      {"case2:expect.max_lateral_estimation_error", {"case 2 lateral estimation error [m]", "2 mm (MoCap)"}},
      {"case2:expect.ball_inside_feasible", {"analysis fed with case 2's errors: ball inside the feasible set", "yes"}},
      {"case2:expect.max_lateral_velocity",
       {"case 2 max lateral velocity at the foot switches after step 10 [m/s] (regression bound 0.25)",
        "within 0.1"}},
      {"case2:expect.max_typical_window_lateral_velocity",
       {"case 2 typical four-step phase path sampled at the foot switches: median over the windows of four "
        "consecutive switches after step 10 of their max lateral velocity [m/s] (regression bound 0.13)",
        "within 0.1 (Fig. 7b: four steps)"}},
      {"case1-seeds:expect.max_survival_rate", {"case 1 over 20 seeds: fraction that survives", "fails"}},
      {"case2-seeds:expect.min_survival_rate", {"case 2 over 20 seeds: fraction that balances 50 steps", "balances"}},
      {"lip-case1:expect.max_survival_rate", {"LIP, case 1 errors (0.03 / 0.045): fraction surviving 1000 steps", "-"}},
      {"lip-case1:expect.ball_inside_feasible", {"analysis, case 1 errors 0.03 / 0.045: ball inside", "no (Fig. 5b)"}},
      {"lip-case2:expect.min_steps", {"LIP, case 2 errors (0.002 / 0.015): steps of every seed", "-"}},
      {"lip-case2:expect.min_survival_rate", {"LIP, case 2 errors: fraction surviving 1000 steps", "-"}},
      {"lip-case2:expect.max_lateral_velocity", {"LIP, case 2 errors: max lateral velocity [m/s]", "-"}},
      {"lip-case2:expect.ball_inside_feasible", {"analysis, case 2 errors 0.002 / 0.015: ball inside", "yes (Fig. 5b)"}},
  };
  return texts;
}

// Paper figures the experiments do not assert, because PAB does not reach
// them: measured and shown, never hidden, never counted as a pass.
struct Deviation {
  const char* run;
  const char* metric;
  const char* claim;
  const char* paper;
  double low, high;  // the paper's band
  // When set, the band's upper end is this metric of the same run instead
  // of `high` (a radius against the run's own feasible radius).
  const char* high_metric = nullptr;
};
constexpr Deviation kDeviations[] = {
    {"case2", "max_abs_ydot", "case 2 max lateral velocity at the switches after step 10 [m/s]", "within 0.1", 0.0, 0.1},
    // Asserted only as a regression bound: at the paper's figure over seeds.
    {"case2", "typical_window_abs_ydot",
     "case 2 typical four-step phase path sampled at the foot switches: median over the windows of four consecutive "
     "switches after step 10 of their max lateral velocity [m/s]",
     "within 0.1 (Fig. 7b: four steps)", 0.0, 0.1},
    // Fig. 7(b) draws the continuous phase path: the true base at every tick,
    // whose velocity between the switches their samples above miss.
    {"case2", "typical_window_abs_ydot_ticks",
     "case 2 typical four-step phase path, the true base at every tick: median over the windows of four steps "
     "after step 10 of their max lateral velocity [m/s]",
     "within 0.1 (Fig. 7b: four steps)", 0.0, 0.1},
    {"case2", "max_abs_ydot_ticks", "case 2 max lateral velocity after step 10, the true base at every tick [m/s]",
     "within 0.1", 0.0, 0.1},
    {"case2-seeds", "typical_window_abs_ydot",
     "case 2 over 20 seeds: worst seed's typical four-step phase path, sampled at the switches [m/s]",
     "within 0.1 (Fig. 7b)", 0.0, 0.1},
    // The asserted case-2 row is one seed's draw; where the seeds center.
    {"case2-seeds", "median_seed_typical_window_abs_ydot",
     "case 2 over 20 seeds: the median seed's typical four-step phase path, sampled at the switches [m/s]",
     "within 0.1 (Fig. 7b)", 0.0, 0.1},
    // The paper's planner and errors alone, without the robot: the strict
    // maximum over a run is not 0.1 even on the model it plans with.
    {"lip-case2-run", "median_seed_max_abs_ydot",
     "LIP with case 2's errors, 100-step runs: median over 1000 seeds of the max lateral velocity after step 10 [m/s]",
     "within 0.1", 0.0, 0.1},
    // The asserted upper end is the median seed's (case1-seeds); one seed's
    // value is the median of its few steps before the fall, a draw.
    {"case1", "median_landing_error_within_reach",
     "case 1 median landing error of the steps within reach (before the first step planned beyond it) [m]",
     "0.01 to 0.05", 0.01, 0.05},
    {"case1-seeds", "median_landing_error_within_reach",
     "case 1 over 20 seeds: worst seed's median landing error of the steps within reach [m]", "0.01 to 0.05", 0.01, 0.05},
    {"case1", "median_landing_error", "case 1 median landing error over every step after sim.skip_steps (1), to the fall [m]",
     "0.01 to 0.05", 0.01, 0.05},
    {"case2", "analysis_max_ball_radius",
     "analysis fed with case 2's largest errors: ball radius, inside if <= the feasible radius (0.70)", "inside (yes)", 0.0,
     0.0, "analysis_feasible_radius"},
    // Sec. III-D, Fig. 4: the humanoids on damped passive ankles, in
    // simulation; "walks" is taken as the experiment's 20 steps.
    {"valkyrie-oracle", "min_steps_completed", "Valkyrie on damped passive ankles (oracle): steps before a fall, of 20",
     "walks (Fig. 4)", 20.0, 1e9},
    {"atlas-oracle", "min_steps_completed", "Atlas on damped passive ankles (oracle): steps before a fall, of 20",
     "walks (Fig. 4)", 20.0, 1e9},
};

// A measured value of one run against the spread another run predicts for
// it: PAB's own cross-checks between the closed loop and the paper's model,
// asserted (a failure fails the reproduction).
struct Consistency {
  const char* run;
  const char* metric;
  const char* claim;
  const char* paper;
  const char* reference_run;
  const char* low_metric;
  const char* high_metric;
};
constexpr Consistency kConsistencies[] = {
    {"case2", "max_abs_ydot",
     "case 2 max lateral velocity at the switches after step 10 within the 10-90 % range the LIP gives for the same errors and run "
     "length (lip-case2-run) [m/s]",
     "the planner analysed on the LIP (Sec. IV-B)", "lip-case2-run", "p10_seed_max_abs_ydot", "p90_seed_max_abs_ydot"},
};

std::string format(double v) {
  if (std::isnan(v)) return "no data";  // a statistic over nothing (summary.json: null), or absent
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

// Where a run's lateral landing errors come from: its log's split by cause
// (pab analyze landing on the run, after its sim.skip_steps), as Markdown.
std::string landingSplitTable(const fs::path& run) {
  LandingAnalysisOptions options;
  const fs::path log = run / "log.csv";
  LandingAnalysis a;
  try {
    options.skip_steps = resolveExperiment((run / "experiment.yaml").string()).config.sim.skip_steps;
    a = analyzeLandings(readTraceCsv(log), nullptr, options, log.string(), "");
  } catch (const InputError& e) {  // e.g. case 2 fell before the skip: a result, not bad input
    return std::string("No step to split: ") + e.what() + "\n";
  }
  std::ostringstream out;
  out << "| planned lateral step [m] | steps | landed | base prediction | tilt | unfinished swing | joint tracking | "
         "estimation |\n|---|---|---|---|---|---|---|---|\n";
  for (const LandingBin& b : a.bins) {
    out << "| " << format(b.low) << (std::isinf(b.high) ? " -" : " - " + format(b.high)) << " | " << b.steps;
    for (const double v : {b.landed, b.base_prediction, b.tilt, b.unfinished_swing, b.joint_tracking, b.estimation})
      out << " | " << format(v);
    out << " |\n";
  }
  return out.str();
}

// A number of a summary object: `fallback` when the key is absent, NaN when
// it is null (no data), else its value.
constexpr double kAbsent = kNoData;  // a metric the run did not report

double number(const Json& object, const char* key, double fallback) {
  if (!object.contains(key)) return fallback;
  const Json& v = object[key];
  return v.is_null() ? kNoData : v.get<double>();
}

Json readJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("reproduce: missing " + path.string());
  return Json::parse(in);
}

// How one child ended.
struct JobEnd {
  bool started = false;
  bool finished = false;
  int code = -1;    // its exit status, when it exited
  int signal = 0;   // the signal that ended it, or 0
};

struct JobsOutcome {
  std::vector<JobEnd> ends;  // per job of the list
  bool interrupted = false;  // SIGINT / SIGTERM / SIGHUP to pab, or a child that was interrupted
  std::string failure;       // a child that could not start or crashed: why; "" otherwise
};

std::string signalText(int signal) {
  const char* name = ::sigabbrev_np(signal);
  return "signal " + std::to_string(signal) + (name ? std::string(" (SIG") + name + ")" : std::string());
}

// Runs the jobs, `o.jobs` at a time; each child's output goes to
// runs/<name>.log. Each child leads its own process group, so a stop reaches
// the processes it forks (seed workers, sweep points) too. On an interrupt
// (the flag of the caller's InterruptScope), or a child that crashed or was
// interrupted, no further job starts and the running ones are sent SIGINT
// (they stop as `pab run` does) and waited for: pab never returns with a
// child still writing.
JobsOutcome runJobs(const std::vector<Job>& list, const ReproduceOptions& o, const fs::path& runs,
                    std::chrono::steady_clock::time_point start) {
  JobsOutcome outcome;
  outcome.ends.resize(list.size());
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  bool stopping = false;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const auto stop = [&] {
    if (stopping) return;
    stopping = true;
    for (const auto& [pid, index] : running) ::kill(-pid, SIGINT);
  };
  if (!o.quiet)  // the first run to end (the longest starts first) may take half a minute
    std::fprintf(stderr, "reproduce: %zu runs, %d at a time, each one's output in %s/<name>.log\n", list.size(),
                 o.jobs, runs.string().c_str());
  while (true) {
    while (!stopping && !interruptFlag().load() && next < list.size() && static_cast<int>(running.size()) < o.jobs) {
      const std::size_t index = next++;
      const Job& job = list[index];
      std::vector<std::string> argv_strings{o.self};
      argv_strings.insert(argv_strings.end(), job.args.begin(), job.args.end());
      std::vector<char*> argv;
      for (std::string& a : argv_strings) argv.push_back(a.data());
      argv.push_back(nullptr);
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      const std::string log = (runs / (job.name + ".log")).string();
      posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&actions, 1, 2);
      posix_spawnattr_t attributes;
      posix_spawnattr_init(&attributes);
      posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
      posix_spawnattr_setpgroup(&attributes, 0);  // its own group, led by itself
      pid_t pid = 0;
      const int rc = posix_spawn(&pid, o.self.c_str(), &actions, &attributes, argv.data(), environ);
      posix_spawn_file_actions_destroy(&actions);
      posix_spawnattr_destroy(&attributes);
      if (rc != 0) {
        outcome.failure = "cannot start " + o.self + " for " + job.name + ": " + std::strerror(rc);
        stop();
        break;
      }
      running[pid] = index;
      outcome.ends[index].started = true;
    }
    if (interruptFlag().load()) {
      outcome.interrupted = true;
      stop();
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      // None has ended: look again soon (a signal cuts the sleep short).
      ::usleep(20000);
      continue;
    }
    if (pid < 0) throw std::runtime_error(std::string("reproduce: waitpid failed: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t index = it->second;
    const std::string& name = list[index].name;
    running.erase(it);
    ++done;
    JobEnd& end = outcome.ends[index];
    end.finished = true;
    if (WIFEXITED(status)) end.code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) end.signal = WTERMSIG(status);
    if (end.code == 130 || end.signal == SIGINT || end.signal == SIGTERM || end.signal == SIGHUP) {
      // Interrupted: by pab's stop, or by someone else, which stops the rest too.
      if (!stopping) outcome.interrupted = true;
      stop();
    } else if (end.signal != 0 || (end.code != 0 && end.code != 1)) {
      // 0: passed, 1: an expectation failed (read from its summary.json
      // after the runs); anything else is a broken run.
      if (outcome.failure.empty())
        outcome.failure = name + " crashed (" + (end.signal ? "killed by " + signalText(end.signal)
                                                              : "exit status " + std::to_string(end.code)) +
                          "), see " + (runs / (name + ".log")).string();
      stop();
    }
    if (!o.quiet)
      std::fprintf(stderr, "reproduce: %-18s %s (%zu/%zu, %.0f s)\n", name.c_str(),
                   end.code == 0 || end.code == 1                                              ? "done"
                   : end.code == 130 || end.signal == SIGINT || end.signal == SIGTERM || end.signal == SIGHUP ? "interrupted"
                                                                                       : "failed",
                   done,
                   list.size(), elapsed());
  }
  return outcome;
}

}  // namespace

SufficiencyCount certifiedFalls(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("reproduce: missing " + csv.string());
  const std::vector<std::vector<std::string>> rows =
      csvRecords(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  if (rows.empty()) throw std::runtime_error("reproduce: " + csv.string() + " is empty");
  const std::vector<std::string>& header = rows.front();
  const auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("reproduce: " + csv.string() + " has no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t point = column("point"), status = column("status"),
                    inside = column("analysis_ball_inside_feasible"), survival = column("survival_rate"),
                    seeds_run = column("seeds_run");
  // A cell as a number; empty (not reported, or no data) or unreadable is NaN.
  const auto value = [](const std::string& cell) {
    if (cell.empty()) return kNoData;
    try {
      std::size_t used = 0;
      const double v = std::stod(cell, &used);
      return used == cell.size() ? v : kNoData;
    } catch (const std::exception&) {
      return kNoData;
    }
  };
  SufficiencyCount s;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string>& f = rows[r];
    if (f.size() == 1 && f[0].empty()) continue;  // a blank line
    ++s.points;
    if (f.size() <= std::max({point, status}) || f[status] != "completed")
      s.unfinished.push_back("point " + (f.size() > point ? f[point] : std::to_string(s.points)) + ": status " +
                             (f.size() > status && !f[status].empty() ? f[status] : "missing"));
    if (f.size() <= std::max({inside, survival, seeds_run}) || f[inside] != "1") continue;
    ++s.certified_points;
    const double seeds = value(f[seeds_run]), rate = value(f[survival]);
    if (std::isnan(seeds) || std::isnan(rate)) {
      ++s.no_data_points;  // certified, but nothing says how its seeds did
      continue;
    }
    s.certified_seeds += std::lround(seeds);
    s.fallen_seeds += std::lround((1.0 - rate) * seeds);
  }
  return s;
}

namespace {

// The first three cells of each data row of a CSV file (log.csv: seed,
// step, t; trace.csv: seed, t, phase), as numbers.
std::vector<std::array<double, 3>> firstThreeColumns(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::array<double, 3>> rows;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::array<double, 3> cells{};
    std::string cell;
    for (double& c : cells) c = std::getline(row, cell, ',') ? std::stod(cell) : std::nan("");
    rows.push_back(cells);
  }
  return rows;
}

// (step, touch-down time) of the first seed's rows of a sim run's log.csv.
std::vector<std::pair<int, double>> touchDowns(const fs::path& log) {
  std::vector<std::pair<int, double>> out;
  const auto rows = firstThreeColumns(log);
  for (const auto& [seed, s, t] : rows)
    if (seed == rows.front()[0]) out.emplace_back(static_cast<int>(std::lround(s)), t);
  return out;
}

// Times in [t0, t1] at which a traced run enters single support (trace.csv
// column 3, the walking phase, becomes Swing): Fig. 6's black lines.
std::vector<double> singleSupportStarts(const fs::path& trace, double t0, double t1) {
  std::vector<double> starts;
  long previous = -1;
  const long swing = static_cast<long>(control::WalkPhase::Swing);
  for (const auto& [seed, time, phase] : firstThreeColumns(trace)) {
    const long now = std::lround(phase);
    if (now == swing && previous != swing && time >= t0 && time <= t1) starts.push_back(time);
    previous = now;
  }
  return starts;
}

std::string quoted(const fs::path& p) {
  std::string out = "'";
  for (char c : p.string()) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// The time the base is released (Fig. 6 and 7 start there): the run's own
// robot file's timing.release_time (runs/case2/robot.yaml, the resolved robot
// `pab run` writes), else the robot files' default.
double releaseTime(const fs::path& robot_yaml) {
  const double fallback = RobotTiming{}.release_time;
  try {
    std::ifstream in(robot_yaml);
    if (!in) throw std::runtime_error("missing");
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const YAML::Node release = config::parseYaml(text, robot_yaml.string())["timing"]["release_time"];
    if (release.IsDefined() && release.IsScalar()) return release.as<double>();
  } catch (const std::exception&) {
  }
  std::fprintf(stderr, "pab: %s gives no timing.release_time: the figures start at %g s\n", robot_yaml.c_str(),
               fallback);
  return fallback;
}

// Fig. 6 and 7 from the traces, their columns found by name (trace.csv's
// header, SimStepBackend::traceColumns).
void drawFigures(const fs::path& out, const fs::path& runs, const Json& case1, double release) {
  const fs::path fig = out / "figures";
  fs::create_directories(fig);
  const fs::path t1 = runs / "case1" / "trace.csv", t2 = runs / "case2" / "trace.csv";
  const std::map<std::string, int> c1 = csvColumnNumbers(t1), c2 = csvColumnNumbers(t2);
  // "($N)" of a column. A trace without it (a renamed column) draws nothing
  // there and says so, rather than failing the whole reproduction.
  const auto col = [](const std::map<std::string, int>& c, const std::string& name) {
    const auto it = c.find(name);
    if (it != c.end()) return "($" + std::to_string(it->second) + ")";
    if (!c.empty()) std::fprintf(stderr, "pab: trace.csv has no column '%s': its curve is left out\n", name.c_str());
    return std::string("(NaN)");
  };
  const double fall = number(case1["metrics"], "first_fall_time", -1.0);
  const double a0 = release, a1 = fall > 0.0 ? fall : release + 2.0;
  const StepWindow b = fig7bWindow(touchDowns(runs / "case2" / "log.csv"));
  std::ostringstream s;
  s << "set terminal pngcairo size 900,600 noenhanced\nset datafile separator ','\nset grid\nset key top right\n";
  // Fig. 6 as the paper draws it: x, y and z, the black lines where double
  // support gives way to single support, over three seconds of case 2.
  const double w0 = release + 5.0, w1 = release + 8.0;
  std::string phase_lines;
  for (double t : singleSupportStarts(t2, w0, w1))
    phase_lines += "set arrow from " + std::to_string(t) + ", graph 0 to " + std::to_string(t) +
                   ", graph 1 nohead lc rgb 'black' lw 0.5\n";
  // One panel per axis; `curves` are (column prefix, gnuplot style) pairs.
  const auto fig6 = [&](const char* file, const char* title, const char* quantity, const char* unit,
                        const std::vector<std::pair<std::string, std::string>>& curves) {
    s << "set terminal pngcairo size 900,1000 noenhanced\nset output " << quoted(fig / file) << "\n"
      << "set multiplot layout 3,1 title " << quoted(fs::path(title)) << "\nset xrange [" << w0 << ":" << w1 << "]\n"
      << phase_lines << "set key outside top center horizontal\n";
    for (const char* axis : {"x", "y", "z"}) {
      s << (std::string(axis) == "z" ? "set xlabel 'time [s]'\n" : "unset xlabel\n") << "set ylabel '" << quantity
        << axis << " " << unit << "'\nplot ";
      for (std::size_t k = 0; k < curves.size(); ++k)
        s << (k ? ", " : "") << (k ? "''" : quoted(t2)) << " every ::1 using " << col(c2, "t") << ":"
          << col(c2, curves[k].first + axis) << " " << curves[k].second;
      s << "\n";
    }
    s << "unset multiplot\nunset arrow\nunset xrange\nunset xlabel\nset key inside top right vertical\n"
      << "set terminal pngcairo size 900,600 noenhanced\n";
  };
  fig6("fig6a_base_position.png",
       "Fig. 6(a) case 2: base and CoM position, kinematics vs truth (black lines: double to single support)", "",
       "[m]",
       {{"", "with lines lw 2 title 'true base'"},
        {"kin_", "with lines title 'kinematics-only base'"},
        {"kin_com_", "with lines lw 2 dt 3 title 'kinematics-only CoM'"},
        {"est_", "with lines dt 2 title 'fused base (MoCap)'"}});
  fig6("fig6b_base_velocity.png",
       "Fig. 6(b) case 2: base velocity, kinematics vs truth (black lines: double to single support)", "v", "[m/s]",
       {{"v", "with lines lw 2 title 'true'"},
        {"kin_v", "with lines title 'kinematics only'"},
        {"est_v", "with lines dt 2 title 'fused (MoCap)'"}});
  const std::string case1_t = col(c1, "t"), case1_y = col(c1, "y"), case1_vy = col(c1, "vy");
  s << "set output " << quoted(fig / "fig7a_case1_phase.png") << "\n"
    << "set title 'Fig. 7(a) case 1: lateral phase path from release to the fall'\n"
    << "set xlabel 'y [m]'\nset ylabel 'ydot [m/s]'\n"
    << "plot " << quoted(t1) << " every ::1 using (" << case1_t << ">=" << a0 << " && " << case1_t << "<=" << a1
    << " ? " << case1_y << " : NaN):" << case1_vy << " with lines title 'true base'\n";
  const std::string case2_t = col(c2, "t"), case2_y = col(c2, "y");
  s << "set output " << quoted(fig / "fig7b_case2_phase.png") << "\n"
    << "set title " << quoted(fs::path(b.title)) << "\n";
  if (b.empty())  // an empty frame that says so (a plot of no point would leave a 0-byte PNG)
    s << "set label 1 'no data' at graph 0.5, graph 0.5 center\nplot [0:1] [0:1] NaN notitle\nunset label 1\n";
  else
    s << "plot " << quoted(t2) << " every ::1 using (" << case2_t << ">=" << b.t0 << " && " << case2_t
      << "<=" << b.t1 << " ? " << case2_y << " : NaN):" << col(c2, "vy") << " with lines title 'true base'\n";
  s << "set output " << quoted(fig / "fig7c_estimation_error.png") << "\n"
    << "set title 'Fig. 7(c): lateral base estimation error'\n"
    << "set xlabel 'time [s]'\nset ylabel 'estimate - true y [m]'\n"
    << "plot " << quoted(t1) << " every ::1 using " << case1_t << ":(" << col(c1, "kin_y") << "-" << case1_y
    << ") with lines title 'case 1: kinematics (used)', " << quoted(t2) << " every ::1 using " << case2_t << ":("
    << col(c2, "kin_y") << "-" << case2_y << ") with lines title 'case 2: kinematics (not used)', " << quoted(t2)
    << " every ::1 using " << case2_t << ":(" << col(c2, "est_y") << "-" << case2_y
    << ") with lines lw 2 title 'case 2: fused (used)'\n";
  s << "set output " << quoted(fig / "fig7d_case2_position.png") << "\n"
    << "set title 'Fig. 7(d) case 2: base position'\n"
    << "set xlabel 'time [s]'\nset ylabel 'position [m]'\n"
    << "plot " << quoted(t2) << " every ::1 using " << case2_t << ":" << col(c2, "x")
    << " with lines title 'x', '' every ::1 using " << case2_t << ":" << case2_y << " with lines title 'y'\n";
  fs::path gp = fig / "figures.gp";
  std::ofstream(gp) << s.str();
  runGnuplot(s.str());
  for (const char* png : {"fig5a_phase.png", "fig5b_uncertainty.png"}) {
    const fs::path from = runs / "uncertainty" / "figures" / png;
    if (fs::exists(from)) fs::copy_file(from, fig / png, fs::copy_options::overwrite_existing);
  }
}

// Why a job that exited 0 or 1 did not end as a whole run ("" if it did):
// a crashed or broken child, as against one whose expectation failed (exit 1
// with every output written, a FAIL in the report). Run jobs: summary.json
// readable and complete, run.json's status completed (exit 0) or
// expectations_failed (exit 1). `summary` is the run's summary.json.
std::string brokenRun(const Job& job, const JobEnd& end, const fs::path& runs, Json& summary) {
  const fs::path dir = runs / job.name;
  const std::string exited = "exit status " + std::to_string(end.code);
  Json record;
  std::string status = "unknown", message;
  try {
    record = readJson(dir / "run.json");
    if (record.contains("status") && record["status"].is_string()) status = record["status"].get<std::string>();
    if (record.contains("message") && record["message"].is_string()) message = record["message"].get<std::string>();
  } catch (const std::exception&) {
    record = Json();
  }
  const std::string says = record.is_null() ? std::string("no readable run.json")
                                            : "run.json: status " + status + (message.empty() ? "" : ", " + message);
  if (job.name == "uncertainty") {
    if (!fs::exists(dir / "uncertainty.json")) return exited + " without writing uncertainty.json (" + says + ")";
    if (end.code != 0 || status != "completed") return exited + ", " + says;
    return {};
  }
  if (job.name == "sufficiency") {
    if (!fs::exists(dir / "sweep.csv")) return exited + " without writing sweep.csv";
    SufficiencyCount count;
    try {
      count = certifiedFalls(dir / "sweep.csv");
    } catch (const std::exception& e) {
      return exited + ", " + e.what();
    }
    if (count.points == 0) return exited + ", sweep.csv has no point";
    if (!count.unfinished.empty()) {
      std::string which;
      for (const std::string& u : count.unfinished) which += (which.empty() ? "" : "; ") + u;
      return exited + ", " + std::to_string(count.unfinished.size()) + " of " + std::to_string(count.points) +
             " points did not complete (" + which + ")";
    }
    // Its points carry no expectations: every one completed, so it exits 0.
    if (end.code != 0) return exited + " though every point completed";
    return {};
  }
  if (!fs::exists(dir / "summary.json")) return exited + " without writing summary.json (" + says + ")";
  try {
    readSummary(dir);  // its shape
    summary = readJson(dir / "summary.json");
  } catch (const std::exception& e) {
    return exited + " with an invalid summary.json: " + e.what();
  }
  if (!summary.value("complete", false))
    return exited + ", its summary.json is not of a complete run (\"complete\": false; " + says + ")";
  const std::string expected = end.code == 0 ? "completed" : "expectations_failed";
  if (status != expected || summary.value("passed", false) != (end.code == 0))
    return exited + " but " + says + " and summary.json \"passed\": " + (summary.value("passed", false) ? "true" : "false");
  return {};
}

// The top-level summary.json and report.md of a reproduction that is not
// (or not yet) whole: which runs finished, which did not, and why.
// Which binary wrote the reproduction, how it was called and when (each run
// has its own run.json; this is the report's as a whole).
Json provenance(const ReproduceOptions& o, std::chrono::system_clock::time_point start) {
  const BuildInfo& build = buildInfo();
  return {{"pab_version", build.version}, {"git", build.git}, {"build_type", build.build_type},
          {"command_line", o.command_line}, {"start_utc", utcIso(start)}};
}

void writeIncomplete(const RunDirectory& dir, const std::vector<Job>& list, const JobsOutcome& outcome,
                     const Json& provenance, const std::string& status, const std::string& message) {
  Json finished = Json::array(), unfinished = Json::array(), not_started = Json::array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JobEnd& end = outcome.ends.size() > i ? outcome.ends[i] : JobEnd{};
    (end.finished && (end.code == 0 || end.code == 1) ? finished : unfinished).push_back(list[i].name);
    if (!end.started) not_started.push_back(list[i].name);
  }
  Json summary;
  summary["complete"] = false;
  summary["passed"] = false;
  summary["status"] = status;
  summary["message"] = message;
  summary["provenance"] = provenance;
  summary["finished"] = finished;
  summary["unfinished"] = unfinished;  // not_started among them
  summary["not_started"] = not_started;
  dir.writeJson("summary.json", summary);
  std::string names, never;
  for (const auto& n : unfinished)
    if (std::find(not_started.begin(), not_started.end(), n) == not_started.end())
      names += (names.empty() ? "" : ", ") + n.get<std::string>();
  for (const auto& n : not_started) never += (never.empty() ? "" : ", ") + n.get<std::string>();
  dir.writeAtomic("report.md", "# PAB reproduction of Kim et al. 2018: not complete\n\n" + message +
                                   ".\n\nRuns started that did not finish: " + (names.empty() ? "none" : names) +
                                   ". Not started: " + (never.empty() ? "none" : never) +
                                   ". Every run started is in `runs/` (its output in `runs/<name>.log`); no claim "
                                   "is tabulated.\n");
}

}  // namespace

ReproduceResult reproducePaper(const ReproduceOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (o.jobs < 1) throw std::invalid_argument("reproduce: --jobs must be >= 1");
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "reproduce-%Y%m%dT%H%M%SZ", std::gmtime(&t));
  const RunDirectory dir = RunDirectory::createNamed(o.root, stamp, o.out);
  const Json written_by = provenance(o, now);
  const fs::path runs = dir.path() / "runs";
  fs::create_directories(runs);

  // Ctrl-C, SIGTERM or SIGHUP: the children are stopped and waited for, the
  // directory says what finished, and pab exits 130.
  InterruptScope interrupt;
  const std::vector<Job> list = jobs(runs, o.jobs, o.figures);
  // Until the end, the directory says it is not a whole reproduction (also
  // if pab is killed outright).
  writeIncomplete(dir, list, {}, written_by, "running", "pab reproduce was still running (or was killed)");
  const JobsOutcome outcome = runJobs(list, o, runs, start);
  ReproduceResult result;
  result.directory = dir.path();
  if (!outcome.failure.empty()) {
    const std::string message = "reproduce: " + outcome.failure;
    writeIncomplete(dir, list, outcome, written_by, "failed", message);
    throw std::runtime_error(message);
  }
  if (outcome.interrupted) {
    result.interrupted = true;
    result.message = "interrupted (" + (interruptFlag().load() ? interruptSignalName() : "a run was interrupted") +
                     "): the runs still going were stopped";
    writeIncomplete(dir, list, outcome, written_by, "interrupted", "reproduce: " + result.message);
    result.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  std::map<std::string, Json> summaries;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Json summary;
    if (const std::string why = brokenRun(list[i], outcome.ends[i], runs, summary); !why.empty()) {
      const std::string message = "reproduce: " + list[i].name + " crashed or did not finish: " + why + ", see " +
                                  (runs / (list[i].name + ".log")).string();
      writeIncomplete(dir, list, outcome, written_by, "failed", message);
      throw std::runtime_error(message);
    }
    if (!summary.is_null()) summaries[list[i].name] = summary;
  }

  Json claims = Json::array();
  bool passed = true;
  std::ostringstream table;
  table << "| claim | paper | measured | verdict |\n|---|---|---|---|\n";
  const std::vector<std::string> claim_runs{"case1", "case2", "case1-seeds", "case2-seeds", "lip-case1", "lip-case2"};
  for (const std::string& run : claim_runs) {
    for (const Json& v : summaries[run]["expectations"]) {
      const std::string key = run + ":" + v["key"].get<std::string>();
      const auto text = claimTexts().find(key);
      const std::string claim = text != claimTexts().end() ? text->second.claim : key;
      const std::string paper = text != claimTexts().end() ? text->second.paper : "-";
      const bool ok = v["passed"].get<bool>();
      passed = passed && ok;
      const std::string measured = format(number(v, "value", kAbsent)) + " (" + v["relation"].get<std::string>() +
                                   " " + format(number(v, "limit", kAbsent)) + ")";
      table << "| " << claim << " | " << paper << " | " << measured << " | " << (ok ? "pass" : "FAIL") << " |\n";
      claims.push_back({{"run", run}, {"key", v["key"]}, {"claim", claim}, {"paper", paper},
                        {"value", v["value"]}, {"relation", v["relation"]}, {"limit", v["limit"]},
                        {"verdict", ok ? "pass" : "fail"}});
    }
  }
  // The other runs' expectations (the oracle's, the LIP's 100-step run):
  // not the paper's claims, but asserted all the same: a failure fails the
  // reproduction and is listed.
  Json other = Json::array();
  std::ostringstream other_table;
  other_table << "| run | expectation | measured | verdict |\n|---|---|---|---|\n";
  for (const Job& job : list) {
    if (std::find(claim_runs.begin(), claim_runs.end(), job.name) != claim_runs.end() || !summaries.contains(job.name))
      continue;
    for (const Json& v : summaries[job.name]["expectations"]) {
      const bool ok = v["passed"].get<bool>();
      passed = passed && ok;
      other_table << "| " << job.name << " | " << v["key"].get<std::string>().substr(std::string("expect.").size())
                  << " | " << format(number(v, "value", kAbsent)) << " (" << v["relation"].get<std::string>() << " "
                  << format(number(v, "limit", kAbsent)) << ") | " << (ok ? "pass" : "FAIL") << " |\n";
      other.push_back({{"run", job.name}, {"key", v["key"]}, {"metric", v["metric"]}, {"value", v["value"]},
                       {"relation", v["relation"]}, {"limit", v["limit"]}, {"verdict", ok ? "pass" : "fail"}});
    }
  }
  for (const Consistency& c : kConsistencies) {
    const double value = number(summaries[c.run]["metrics"], c.metric, kAbsent);
    const Json& reference = summaries[c.reference_run]["metrics"];
    const double low = number(reference, c.low_metric, kAbsent), high = number(reference, c.high_metric, kAbsent);
    const bool ok = value >= low && value <= high;  // false for no data
    passed = passed && ok;
    table << "| " << c.claim << " | " << c.paper << " | " << format(value) << " (in [" << format(low) << ", "
          << format(high) << "]) | " << (ok ? "pass" : "FAIL") << " |\n";
    claims.push_back({{"run", c.run}, {"key", c.metric}, {"claim", c.claim}, {"paper", c.paper}, {"value", value},
                      {"band", {low, high}}, {"verdict", ok ? "pass" : "fail"}});
  }

  {
    const SufficiencyCount c = certifiedFalls(runs / "sufficiency" / "sweep.csv");
    const bool ok = c.certified_points > 0 && c.fallen_seeds == 0 && c.no_data_points == 0;
    passed = passed && ok;
    const std::string claim =
        "Eq. 30 as a sufficient condition: LIP seeds that fell at error bounds whose ball is inside the feasible set "
        "(sweep eq30-sufficiency: delta 0-0.03, eta 0-0.06, every error at its bound; " +
        std::to_string(c.certified_points) + " of " + std::to_string(c.points) + " points certified" +
        (c.no_data_points ? ", " + std::to_string(c.no_data_points) + " of them without data" : std::string()) + ")";
    table << "| " << claim << " | none (Sec. IV-B) | " << c.fallen_seeds << " of " << c.certified_seeds
          << " (== 0) | " << (ok ? "pass" : "FAIL") << " |\n";
    claims.push_back({{"run", "sufficiency"}, {"key", "certified_fallen_seeds"}, {"claim", claim},
                      {"paper", "none (Sec. IV-B)"}, {"value", c.fallen_seeds}, {"relation", "=="}, {"limit", 0},
                      {"verdict", ok ? "pass" : "fail"}});
  }

  for (const Deviation& d : kDeviations) {
    const Json& metrics = summaries[d.run]["metrics"];
    const double value = number(metrics, d.metric, kAbsent);
    const double high = d.high_metric ? number(metrics, d.high_metric, kAbsent) : d.high;
    const bool within = value >= d.low && value <= high;
    table << "| " << d.claim << " | " << d.paper << " | " << format(value) << " | "
          << (within ? "matches (not asserted)" : "deviation (not asserted)") << " |\n";
    claims.push_back({{"run", d.run}, {"key", d.metric}, {"claim", d.claim}, {"paper", d.paper},
                      {"value", value}, {"verdict", within ? "matches" : "deviation"}});
  }

  // The 2 x 2 and the oracle row, as measured (no claims).
  std::ostringstream ablation;
  ablation << "| experiment | steps | fell at step | median landing error [m] | the same, steps within reach [m] | max lateral velocity after sim.skip_steps, at the switches / every tick [m/s] | typical four steps, at the switches / every tick [m/s] | max lateral estimation error [m] |\n|---|---|---|---|---|---|---|---|\n";
  Json rows = Json::object();
  for (const char* run : {"case1", "mocap-no-adjust", "kinematics-adjust", "case2", "mercury-oracle"}) {
    const Json& m = summaries[run]["metrics"];
    ablation << "| " << run << " | " << format(number(m, "min_steps_completed", kAbsent)) << " | "
             << format(number(m, "first_fall_step", kAbsent)) << " | " << format(number(m, "median_landing_error", kAbsent))
             << " | " << format(number(m, "median_landing_error_within_reach", kAbsent)) << " | "
             << format(number(m, "max_abs_ydot", kAbsent)) << " / " << format(number(m, "max_abs_ydot_ticks", kAbsent))
             << " | " << format(number(m, "typical_window_abs_ydot", kAbsent)) << " / "
             << format(number(m, "typical_window_abs_ydot_ticks", kAbsent)) << " | "
             << format(number(m, "max_lateral_estimation_error", kAbsent)) << " |\n";
    rows[run] = m;
  }

  if (o.figures) drawFigures(dir.path(), runs, summaries["case1"], releaseTime(runs / "case2" / "robot.yaml"));

  result.table = table.str();
  result.passed = passed;
  result.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Json summary;
  summary["complete"] = true;
  summary["passed"] = passed;
  summary["provenance"] = written_by;
  summary["claims"] = claims;
  summary["expectations"] = other;  // the other runs' (other_table)
  summary["runs"] = rows;
  for (const char* run : {"case1-seeds", "case2-seeds", "lip-case1", "lip-case2", "lip-case2-run"}) summary["runs"][run] = summaries[run]["metrics"];
  const std::string landing_split = landingSplitTable(runs / "case2");  // before any write: it reads case 2's files
  dir.writeJson("summary.json", summary);

  std::ostringstream report;
  report << "# PAB reproduction of Kim et al. 2018\n\n"
         << "Written by `pab reproduce` (" << format(result.elapsed) << " s wall, " << o.jobs << (o.jobs == 1 ? " job" : " jobs")
         << "; pab " << written_by["pab_version"].get<std::string>() << ", git " << written_by["git"].get<std::string>()
         << ", " << written_by["build_type"].get<std::string>() << ", started " << written_by["start_utc"].get<std::string>()
         << "). "
         << "Every run is in `runs/`; `summary.json` has the numbers.\n\n## Claims\n\n"
         << result.table << "\n## The other runs' expectations\n\n"
         << "Asserted as the claims are (a failure fails the reproduction), though not the paper's figures.\n\n"
         << other_table.str() << "\n## The 2 x 2 and the oracle\n\n" << ablation.str()
         << "\n## Where case 2's landing errors come from\n\n"
         << "Its log's split of each lateral landing error by cause (`pab analyze landing runs/case2`, the steps after "
            "its sim.skip_steps): medians per bin of the planned lateral step [m], + outward, - short "
            "(docs/case1-case2.md).\n\n"
         << landing_split << "\n## Figures\n\n";
  for (const char* f : {"fig5a_phase", "fig5b_uncertainty", "fig6a_base_position", "fig6b_base_velocity",
                        "fig7a_case1_phase", "fig7b_case2_phase", "fig7c_estimation_error", "fig7d_case2_position"})
    report << "![" << f << "](figures/" << f << ".png)\n";
  report << "![sufficiency: LIP seeds balancing over the error bounds](runs/sufficiency/figures/survival_rate.png)\n";
  dir.writeAtomic("report.md", report.str());
  result.table += "\n" + other_table.str() + "\n" + ablation.str();
  return result;
}

}  // namespace pab::runner
