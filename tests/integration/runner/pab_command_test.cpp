// `pab` as a user runs it: from an empty directory outside the repository.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "pab_fixture.hpp"

using namespace pab_test;

namespace {

TEST_F(PabCommand, UnknownCommandIsNamed) {
  const auto r = pab("bogus");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown command 'bogus'"), std::string::npos) << r.err;
}

TEST_F(PabCommand, VersionFlagAndCommandAgree) {
  const auto flag = pab("--version"), command = pab("version");
  EXPECT_EQ(flag.code, 0) << flag.err;
  EXPECT_EQ(flag.out, command.out);
  EXPECT_EQ(flag.out.rfind("pab ", 0), 0u) << flag.out;
}

TEST_F(PabCommand, EveryCommandHasHelp) {
  for (const char* c : {"list", "show", "run", "compare", "sweep", "schema", "version"}) {
    const auto r = pab(std::string(c) + " --help");
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c;
  }
}

TEST_F(PabCommand, ListShowsTheEmbeddedExperiments) {
  const auto r = pab("list");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("lip-case1"), std::string::npos);
  EXPECT_NE(r.out.find("lip-case2"), std::string::npos);
}

// Each class of bad input: exit 2, one line with file:line:column, nothing
// written; several errors of one file, a line each.
TEST_F(PabCommand, BadInputExitsTwoAndWritesNothing) {
  struct Case {
    const char* name;
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"syntax.yaml", "description: d\nsteps: [1,\n", "syntax.yaml:3:1: YAML syntax error"},
      {"unknown.yaml", "description: d\nstesp: 3\n", "unknown.yaml:2:1: unknown key 'stesp' (did you mean 'steps'?)"},
      {"type.yaml", "description: d\nsteps: many\n", "type.yaml:2:8: steps: expected an integer"},
      {"range.yaml", "description: d\nnoise:\n  eta_max: -1\n", "range.yaml:3:12: noise.eta_max = -1 m is out of range [0, 10]"},
      {"enum.yaml", "description: d\nnoise: {distribution: normal}\n", "enum.yaml:2:23: unknown value 'normal' for noise.distribution; allowed: uniform, extreme"},
      {"required.yaml", "steps: 3\n", "required.yaml:1:1: missing required key 'description'"},
      {"extends.yaml", "extends: nowhere\n", "extends.yaml:1:10: unknown experiment 'nowhere'"},
      {"cycle.yaml", "extends: cycle\n", "cyclic extends"},
      {"backend.yaml", "description: d\nbackend: ode\n", "backend.yaml:2:10: unknown backend 'ode'"},
      {"robot.yaml", "description: d\nrobot: talos\n", "robot.yaml:2:8: unknown robot 'talos'"},
      // yaml-cpp would swallow the keys after an unclosed quote, and read only
      // the first of several documents.
      {"quote.yaml", "description: \"d\nsteps: 3\n", "quote.yaml:1:14: YAML syntax error: the double-quoted"},
      {"documents.yaml", "description: d\n---\nsteps: 3\n", "documents.yaml:3:1: a second YAML document"},
  };
  for (const auto& c : cases) {
    write(c.name, c.text);
    const auto r = pab(std::string("run ") + c.name + " --no-figures");
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(nothingWritten()) << c.name;
  }
  // Several errors in one file: all of them, a "pab: file:line:column" line
  // each, in document order.
  write("several.yaml", "description: d\nsteps: many\nsim:\n  skip_step: 3\nplaner: {}\n");
  const auto several = pab("run several.yaml --no-figures");
  EXPECT_EQ(several.code, 2) << several.err;
  EXPECT_NE(several.err.find("pab: several.yaml:2:8: steps: expected an integer, got 'many'\n"
                             "pab: several.yaml:4:3: unknown key 'skip_step' in 'sim' (did you mean 'skip_steps'?)\n"
                             "pab: several.yaml:5:1: unknown key 'planer' (did you mean 'planner'?)\n"),
            std::string::npos)
      << several.err;
  EXPECT_EQ(std::count(several.err.begin(), several.err.end(), '\n'), 3) << several.err;
  EXPECT_TRUE(nothingWritten());
  const auto r = pab("run lip-case2 --set planner.kappa=[0.1] --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("planner.kappa: expected a sequence of 2 numbers"), std::string::npos) << r.err;
  EXPECT_TRUE(nothingWritten());
  // A --set is located at the option itself, without a file's line and column.
  const auto short_run = pab("run mercury-oracle --set steps=2 --out out");
  EXPECT_EQ(short_run.code, 2);
  EXPECT_NE(short_run.err.find("pab: --set steps=2: sim.skip_steps = 10 leaves none"), std::string::npos)
      << short_run.err;
  // A robot-file key given to --set says where robot keys go.
  const auto robot_key = pab("run mercury-oracle --set timing.swing=0.3 --out out");
  EXPECT_EQ(robot_key.code, 2);
  EXPECT_NE(robot_key.err.find("unknown key 'timing'"), std::string::npos) << robot_key.err;
  EXPECT_NE(robot_key.err.find("(timing.swing is a robot-file key, `pab schema robot`: it goes in a robot file that "
                                "`extends` the robot"),
            std::string::npos) << robot_key.err;
  EXPECT_TRUE(nothingWritten());
  // Mistyped names one level down are named, with the closest.
  const std::vector<std::pair<std::string, std::string>> names{
      {"sweep eq30-sufficency", "no sweep named 'eq30-sufficency' (did you mean 'eq30-sufficiency'?)"},
      {"analyze uncertanty", "unknown analyze subcommand 'uncertanty' (did you mean 'uncertainty'?)"},
      {"run lip-case2 --seed -3", "--seed: '-3' is not a whole number >= 0"},
      {"show lip-case2 --seed 18446744073709551615", "--seed: '18446744073709551615' is larger than 9223372036854775807"},
      {"analyze uncertainty --experiment case2", "case2: runs backend sim, which has no error bounds to analyse"},
      {"run lip-case2 --out ''", "--out: the output directory's name is empty"},
      // The wrong kind of thing, said as such.
      {"run eq30-sufficiency", "'eq30-sufficiency' is a sweep, not an experiment: run it with `pab sweep eq30-sufficiency`"},
      {"run rundir", "rundir: a directory, not an experiment file; a run directory's experiment is rundir/experiment.yaml"},
      {"run lip-case2 --out rundir/experiment.yaml", "a file of that name exists"},
      // A value the backend would not read.
      {"run lip-case2 --set sim.estimator=oracle", "--set sim.estimator=oracle: backend lip does not read sim.estimator"},
      // Located at the --set typed, not at the experiment's sim.skip_steps.
      {"run case2 --set steps=5", "pab: --set steps=5: sim.skip_steps = 10 leaves none of the 5 steps"},
  };
  fs::create_directories(dir_ / "rundir");
  write("rundir/experiment.yaml", "description: d\n");
  for (const auto& [args, message] : names) {
    const auto e = pab(args);
    EXPECT_EQ(e.code, 2) << args << ": " << e.err;
    EXPECT_NE(e.err.find(message), std::string::npos) << args << ": " << e.err;
  }
  EXPECT_TRUE(nothingWritten());
}

// `--set KEY=~` unsets a key (experiments/README.md: "~ for unset").
TEST_F(PabCommand, TildeUnsetsAKeyAsTheDocsSay) {
  for (const char* unset : {"'expect.min_steps=~'", "expect.min_steps=null"}) {
    const auto r = pab(std::string("show lip-case2 --set ") + unset);
    ASSERT_EQ(r.code, 0) << unset << ": " << r.err;
    EXPECT_NE(r.out.find("\n  min_steps: ~"), std::string::npos) << unset;
  }
  // Nothing after '=' is a missing value (an empty shell variable), not an unset.
  const auto empty = pab("show lip-case2 --set expect.min_steps=");
  EXPECT_EQ(empty.code, 2);
  EXPECT_EQ(empty.out, "");
  EXPECT_EQ(empty.err, "pab: --set expect.min_steps=: no value after '=' in 'expect.min_steps=' (write "
                       "expect.min_steps=~ to unset the key)\n");
}

// run.json's command line is the one typed, quoted for a shell: pasted, it
// runs the same experiment again.
TEST_F(PabCommand, RecordedCommandLineRunsAgain) {
  // (exit 1: 20 steps fail lip-case2's 1000-step expectation; the run is whole)
  ASSERT_EQ(pab("run lip-case2 --set steps=20 --set 'description=a b' -q --no-figures --out first").code, 1);
  const auto record = nlohmann::json::parse(readFile(dir_ / "first" / "run.json"));
  const std::string line = record["command_line"];
  EXPECT_EQ(line, "pab run lip-case2 --set steps=20 --set 'description=a b' -q --no-figures --out first");
  std::string again = line.substr(std::string("pab ").size());
  again.replace(again.find("--out first"), std::string("--out first").size(), "--out second");
  ASSERT_EQ(pab(again).code, 1);
  EXPECT_EQ(readFile(dir_ / "second" / "log.csv"), readFile(dir_ / "first" / "log.csv"));
  // The analysis from experiments records what was typed, not flags it refuses.
  ASSERT_EQ(pab("analyze uncertainty --experiment lip-case1 lip-case2 --no-figures --out unc").code, 0);
  const std::string analysis = nlohmann::json::parse(readFile(dir_ / "unc" / "run.json"))["command_line"];
  EXPECT_EQ(analysis, "pab analyze uncertainty --experiment lip-case1 lip-case2 --no-figures --out unc");
}

// A run directory's experiment.yaml keeps its experiment's name: run again,
// it gives the same log under the same name. A file that extends it is an
// experiment of its own, named after its file.
TEST_F(PabCommand, RunDirectoryExperimentFileKeepsItsName) {
  const auto experiment_name = [&](const char* run) {
    return nlohmann::json::parse(readFile(dir_ / run / "summary.json"))["experiment"].get<std::string>();
  };
  ASSERT_EQ(pab("run lip-case2 --set steps=20 -q --no-figures --out first").code, 1);  // of 1000 steps
  ASSERT_EQ(pab("run first/experiment.yaml -q --no-figures --out again").code, 1);
  EXPECT_EQ(experiment_name("again"), "lip-case2");
  EXPECT_EQ(readFile(dir_ / "again" / "log.csv"), readFile(dir_ / "first" / "log.csv"));
  std::ofstream(dir_ / "child.yaml") << "extends: first/experiment.yaml\nsteps: 10\n";
  ASSERT_EQ(pab("run child.yaml -q --no-figures --out child").code, 1);
  EXPECT_EQ(experiment_name("child"), "child");
  ASSERT_EQ(pab("run child.yaml --set name=renamed -q --no-figures --out renamed").code, 1);
  EXPECT_EQ(experiment_name("renamed"), "renamed");
  std::ofstream(dir_ / "my run.yaml") << "extends: first/experiment.yaml\nsteps: 10\n";  // a name with a space
  ASSERT_EQ(pab("run 'my run.yaml' -q --no-figures --out spaced").code, 1);
  ASSERT_EQ(pab("run spaced/experiment.yaml -q --no-figures --out spaced-again").code, 1);
  EXPECT_EQ(experiment_name("spaced-again"), "my run");
  const auto bad = pab("run lip-case2 --set name=../elsewhere -q --no-figures --out bad");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("names the run directory"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

// A run directory re-runs on the robot recorded in it (robot.yaml and the URDF
// beside it), not on whatever its robot's file holds by then.
TEST_F(PabCommand, RunDirectoryRunsOnTheRobotRecordedInIt) {
  write("stiff.yaml", "extends: mercury\nsim:\n  servo:\n    kp: 400.0\n");
  const std::string run = " --set steps=12 --set robot=stiff.yaml -q --no-figures";
  ASSERT_EQ(pab("run mercury-oracle" + run + " --out first").code, 1);  // 12 of the 200 steps it expects
  EXPECT_TRUE(fs::exists(dir_ / "first" / "mercury.urdf"));
  EXPECT_NE(readFile(dir_ / "first" / "experiment.yaml").find("\nrobot: robot.yaml "), std::string::npos);
  write("stiff.yaml", "extends: mercury\nsim:\n  servo:\n    kp: 250.0\n");  // the file changes afterwards
  ASSERT_EQ(pab("run first/experiment.yaml -q --no-figures --out again").code, 1);
  EXPECT_EQ(readFile(dir_ / "again" / "log.csv"), readFile(dir_ / "first" / "log.csv"));
  ASSERT_EQ(pab("run mercury-oracle" + run + " --out edited").code, 1);
  EXPECT_NE(readFile(dir_ / "edited" / "log.csv"), readFile(dir_ / "first" / "log.csv"));
  for (const char* dir : {"first", "again"})  // the robot's name, not its file
    EXPECT_EQ(nlohmann::json::parse(readFile(dir_ / dir / "summary.json"))["robot"], "stiff") << dir;
}

// The oracle (the true base state) is for tests and ablations: its runs say so in
// the summary, the figures' titles and on the terminal.
TEST_F(PabCommand, OracleRunsSayTheyAreOracle) {
  const auto r = pab("run mercury-oracle --set steps=12 --out oracle");
  EXPECT_EQ(r.code, 1) << r.err;  // 12 of the 200 steps its expectations ask for
  EXPECT_NE(r.out.find("note: oracle estimator: the true base state on the encoders' joint angles, for tests and ablations only"), std::string::npos)
      << r.out;
  const auto summary = nlohmann::json::parse(readFile(dir_ / "oracle" / "summary.json"));
  EXPECT_EQ(summary["estimator"], "oracle");
  EXPECT_EQ(summary["note"], "oracle estimator: the true base state on the encoders' joint angles, for tests and ablations only");
  EXPECT_TRUE(fs::exists(dir_ / "oracle" / "figures" / "lateral_phase.png"));
  ASSERT_EQ(pab("run case2 --set steps=12 --no-figures --out mocap").code, 1);
  const auto mocap = nlohmann::json::parse(readFile(dir_ / "mocap" / "summary.json"));
  EXPECT_EQ(mocap["estimator"], "mocap");
  EXPECT_FALSE(mocap.contains("note"));
}

// `pab model` takes a robot's name, so it runs from any directory.
TEST_F(PabCommand, ModelDescribesAnEmbeddedRobotsUrdf) {
  const auto r = pab("model mercury");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("total mass 20.2752 kg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(6 floating base + 6 joints"), std::string::npos) << r.out;
  EXPECT_EQ(pab("model nosuchrobot").code, 2);
}

TEST_F(PabCommand, ShowOutputRunsAsAFileAndShowsTheSame) {
  const auto a = pab("show lip-case1 --set noise.eta_max=0.04");
  ASSERT_EQ(a.code, 0) << a.err;
  write("shown.yaml", a.out);
  const auto b = pab("show shown.yaml");
  ASSERT_EQ(b.code, 0) << b.err;
  // Identical but for the header comment naming the sources.
  const auto body = [](const std::string& s) { return s.substr(s.find("\ndescription:")); };
  EXPECT_EQ(body(a.out), body(b.out));
}

TEST_F(PabCommand, RunFromAnEmptyDirectoryWritesTheRunDirectory) {
  const auto r = pab("run lip-case2 --seed 1");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(dir_ / "results" / "runs")) runs.push_back(e.path());
  ASSERT_EQ(runs.size(), 1u);
  const fs::path run = runs[0];
  EXPECT_TRUE(run.filename().string().starts_with("lip-case2-"));
  EXPECT_TRUE(run.filename().string().ends_with("Z-s1"));
  for (const char* f : {"experiment.yaml", "log.csv", "summary.json", "run.json", "figures/lateral_phase.png"})
    EXPECT_TRUE(fs::exists(run / f)) << f;
  const auto summary = nlohmann::json::parse(readFile(run / "summary.json"));
  EXPECT_EQ(summary["passed"], true);
  EXPECT_EQ(summary["metrics"]["survival_rate"], 1.0);
  const auto record = nlohmann::json::parse(readFile(run / "run.json"));
  EXPECT_EQ(record["status"], "completed");
  EXPECT_EQ(record["exit_code"], 0);
  const std::string log = readFile(run / "log.csv");
  EXPECT_TRUE(log.starts_with("seed,step,time [s],x [m],xdot [m/s],y [m]"));
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1 + 1000);  // header + seed 1's steps
  // The robot is recorded beside the experiment: `pab show --robot`'s text.
  const auto robot = pab("show lip-case2 --robot");
  ASSERT_EQ(robot.code, 0) << robot.err;
  EXPECT_EQ(readFile(run / "robot.yaml"), robot.out);
}

// columns.md describes every column of the run's log.csv and trace.csv, in
// their order, with the unit their headers carry.
TEST_F(PabCommand, ColumnsFileDescribesEveryLogColumnWithItsHeadersUnit) {
  const auto r = pab("run case2 --set steps=12 --set log.trace_every=100 --out run -q --no-figures");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;  // case 2's 100-step expectations fail; the logs are whole
  const std::string columns = readFile(dir_ / "run" / "columns.md");
  for (const char* csv : {"log.csv", "trace.csv"}) {
    const std::string log = readFile(dir_ / "run" / csv);
    std::stringstream header(log.substr(0, log.find('\n')));
    const std::size_t section = columns.find(std::string("## ") + csv);
    ASSERT_NE(section, std::string::npos) << csv;
    std::size_t at = section;
    int n = 0;
    for (std::string cell; std::getline(header, cell, ','); ++n) {
      const std::size_t bracket = cell.find(" [");
      const std::string name = cell.substr(0, bracket);
      const std::string unit = bracket == std::string::npos ? "" : cell.substr(bracket + 2, cell.size() - bracket - 3);
      // "| name<padding> | unit<padding> | meaning |", after the previous column's row.
      const std::size_t row = columns.find("\n| " + name + " ", at);
      ASSERT_NE(row, std::string::npos) << csv << ": " << name;
      const std::size_t unit_cell = columns.find("| ", row + 3) + 2;
      EXPECT_EQ(columns.substr(unit_cell, columns.find(" ", unit_cell) - unit_cell), unit.empty() ? "" : unit)
          << csv << ": " << name;
      at = row + 1;
    }
    EXPECT_GT(n, 10) << csv;
  }
  EXPECT_NE(columns.find("6 touch-down transition"), std::string::npos);
}

// Every metric a sim or lip run reports is named in experiments/README.md,
// where a user looks up what it measures.
TEST_F(PabCommand, EveryMetricOfTheSimAndLipBackendsIsDocumented) {
  const std::string doc = readFile(fs::path(PAB_SOURCE_DIR) / "experiments" / "README.md");
  for (const char* command : {"run case2 --set steps=12 --out sim -q --no-figures",
                              "run lip-case2 --set steps=20 --out lip -q --no-figures"}) {
    const auto r = pab(command);
    ASSERT_TRUE(r.code == 0 || r.code == 1) << command << r.err;  // short runs: some expectations fail
  }
  for (const char* run : {"sim", "lip"}) {
    const auto metrics = nlohmann::json::parse(readFile(dir_ / run / "summary.json"))["metrics"];
    EXPECT_GT(metrics.size(), 15u) << run;
    for (const auto& [name, value] : metrics.items())
      EXPECT_NE(doc.find("`" + name + "`"), std::string::npos) << run << ": metric " << name << " is not documented";
  }
}

// `pab show --robot`: a variant's robot file with its `extends` applied, its
// own keys and the parent's.
TEST_F(PabCommand, ShowRobotResolvesTheRobotFilesExtends) {
  const auto r = pab("show mercury-oracle --set robot=mercury-alip --robot");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("# robot mercury-alip, fully resolved from: robots/mercury-alip/robot.yaml"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("planner_state: alip"), std::string::npos);   // the variant's key
  EXPECT_NE(r.out.find("landing_offset_y: 0.13"), std::string::npos);  // mercury's
  EXPECT_EQ(r.out.find("\nextends:"), std::string::npos);  // applied, not named
  // An embedded robot by name prints as the experiment that runs it would.
  const auto by_name = pab("show mercury-alip --robot");
  ASSERT_EQ(by_name.code, 0) << by_name.err;
  EXPECT_EQ(by_name.out, r.out);
  // A file that extends a robot without a name of its own goes by its file's.
  write("stiff.yaml", "extends: mercury\nsim:\n  servo:\n    kp: 400.0\n");
  const auto unnamed = pab("show mercury-oracle --set robot=stiff.yaml --robot");
  ASSERT_EQ(unnamed.code, 0) << unnamed.err;
  EXPECT_NE(unnamed.out.find("\nname: stiff "), std::string::npos) << unnamed.out;
}

TEST_F(PabCommand, SameSeedGivesIdenticalBytesAndNoOverwrite) {
  ASSERT_EQ(pab("run lip-case1 --seed 5 --out a --quiet --no-figures").code, 0);
  ASSERT_EQ(pab("run lip-case1 --seed 5 --out b --quiet --no-figures").code, 0);
  EXPECT_EQ(readFile(dir_ / "a" / "log.csv"), readFile(dir_ / "b" / "log.csv"));
  EXPECT_EQ(readFile(dir_ / "a" / "summary.json"), readFile(dir_ / "b" / "summary.json"));
  ASSERT_EQ(pab("run lip-case1 --seed 6 --out c --quiet --no-figures").code, 0);
  EXPECT_NE(readFile(dir_ / "a" / "log.csv"), readFile(dir_ / "c" / "log.csv"));
  const std::string before = readFile(dir_ / "a" / "summary.json");
  const auto again = pab("run lip-case2 --out a --quiet");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("never overwritten"), std::string::npos) << again.err;
  EXPECT_EQ(readFile(dir_ / "a" / "summary.json"), before);
}

// Seeds in worker processes (--jobs) give the bytes of one process: the log,
// the trace and the summary, seeds in order. Three seeds of case 1 (it falls
// within a few steps) over two and three workers, traces on for two seeds.
TEST_F(PabCommand, JobsGiveTheSameRunAsOneProcess) {
  // The 20-seed landing band is no claim about 3 seeds: only the runs' equality is tested.
  const std::string run =
      "run case1-seeds --set seeds=3 --set log.seeds=2 --set log.trace_every=30 "
      "--set expect.max_median_seed_landing_error_within_reach=~ --quiet --no-figures";
  ASSERT_EQ(pab(run + " --out one").code, 0);
  ASSERT_EQ(pab(run + " --out two --jobs 2").code, 0);
  ASSERT_EQ(pab(run + " --out three --jobs 3").code, 0);
  for (const char* file : {"log.csv", "trace.csv", "summary.json"}) {
    const std::string one = readFile(dir_ / "one" / file);
    EXPECT_FALSE(one.empty()) << file;
    EXPECT_EQ(readFile(dir_ / "two" / file), one) << file;
    EXPECT_EQ(readFile(dir_ / "three" / file), one) << file;
  }
  const auto summary = nlohmann::json::parse(readFile(dir_ / "one" / "summary.json"));
  EXPECT_EQ(summary["metrics"]["seeds_run"], 3);
  EXPECT_EQ(pab("run case1-seeds --jobs 0 --out zero").code, 2);  // CLI range check
}

// log.trace_dynamics adds the whole-body state, the ground forces and the
// commanded feet to trace.csv, and they obey Newton: after the release (no
// virtual spring, no push) the CoM momentum changes by (ground forces +
// weight) h every tick.
TEST_F(PabCommand, TraceDynamicsColumnsObeyNewton) {
  const std::string run =
      "run mercury-oracle --set steps=2 --set sim.skip_steps=0 --set log.trace_every=1 --quiet --no-figures";
  ASSERT_EQ(pab(run + " --out plain").code, 1);  // 2 of the 200 steps the experiment expects
  ASSERT_EQ(pab(run + " --set log.trace_dynamics=true --out dynamics").code, 1);
  const std::string plain = readFile(dir_ / "plain" / "trace.csv");
  EXPECT_EQ(std::count(plain.begin(), plain.begin() + static_cast<long>(plain.find('\n')), ','), 23);

  std::ifstream in(dir_ / "dynamics" / "trace.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::size_t start = 0, end; start <= line.size(); start = end + 1) {
    end = std::min(line.find(',', start), line.size());
    header.push_back(line.substr(start, end - start));
  }
  ASSERT_EQ(header.size(), 24u + 30u);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t t = column("t [s]"), fz[2] = {column("right_fz [N]"), column("left_fz [N]")};
  const std::size_t v[3] = {column("com_vx [m/s]"), column("com_vy [m/s]"), column("com_vz [m/s]")};
  const std::size_t f[3][2] = {{column("right_fx [N]"), column("left_fx [N]")},
                               {column("right_fy [N]"), column("left_fy [N]")},
                               {fz[0], fz[1]}};
  column("ang_mom_x [N m s]");
  column("roll [rad]");
  const std::size_t phase = column("phase");
  std::size_t foot[2][3], commanded[2][3];
  for (int side = 0; side < 2; ++side)
    for (int a = 0; a < 3; ++a) {
      const std::string name = std::string(side == 0 ? "right" : "left") + "_foot_" + "xyz"[a] + " [m]";
      foot[side][a] = column(name);
      commanded[side][a] = column("cmd_" + name);
    }
  const double mass = 20.2752, g = 9.81, h = 1.0 / 1500.0;  // kg: the URDF's links; Mercury's gravity and tick
  std::vector<double> previous;
  int checked = 0, swings = 0;
  double worst = 0.0, worst_swing_start = 0.0;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::size_t start = 0, end; start <= line.size(); start = end + 1) {
      end = std::min(line.find(',', start), line.size());
      row.push_back(std::stod(line.substr(start, end - start)));
    }
    ASSERT_EQ(row.size(), header.size());
    if (!previous.empty() && previous[t] > 4.5 + h) {  // released
      for (int axis = 0; axis < 3; ++axis) {
        const double force = row[f[axis][0]] + row[f[axis][1]] - (axis == 2 ? mass * g : 0.0);
        worst = std::max(worst, std::abs(mass * (row[v[axis]] - previous[v[axis]]) - force * h));
      }
      ++checked;
    }
    // A swing's joint trajectory starts at the measured joints, the motor
    // encoders' (the oracle's too), so on its first tick the commanded swing
    // foot (the model's kinematics on the true base) is ODE's true foot but
    // for the swing leg's spring deflection at lift-off.
    if (!previous.empty() && previous[phase] != 5.0 && row[phase] == 5.0) {  // WalkPhase::Swing
      double nearest = 1e9;
      for (int side = 0; side < 2; ++side) {
        double d2 = 0.0;
        for (int a = 0; a < 3; ++a) d2 += std::pow(row[commanded[side][a]] - row[foot[side][a]], 2);
        nearest = std::min(nearest, std::sqrt(d2));
      }
      worst_swing_start = std::max(worst_swing_start, nearest);
      ++swings;
    }
    previous = std::move(row);
  }
  EXPECT_GT(checked, 300);  // two steps' worth of ticks
  EXPECT_LT(worst, 1e-9);   // N s; the contact forces carry the weight
  EXPECT_EQ(swings, 2);
  EXPECT_LT(worst_swing_start, 0.012);  // [m] 9 mm measured (4 um from the true joints); 0.03 rad over the 0.8 m leg: 24 mm
}

// `pab analyze lip` reads a run's dynamics trace: Mercury's single support is
// a LIP only on average (the stiffness in a mid-swing bin is far below g / h).
TEST_F(PabCommand, AnalyzeLipReadsTheRunsDynamicsTrace) {
  const std::string run =
      "run mercury-oracle --set steps=8 --set sim.skip_steps=0 --set log.trace_every=1 --quiet --no-figures";
  ASSERT_EQ(pab(run + " --set log.trace_dynamics=true --out dynamics").code, 1);  // 8 of 200 steps
  const auto r = pab("analyze lip dynamics --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["lip_stiffness_1_s2"].get<double>(), 9.81 / 0.89, 1e-9);  // Mercury's planner (facts)
  EXPECT_NEAR(j["mass_kg"].get<double>(), 20.2752, 1e-6);                 // the URDF's links
  EXPECT_GT(j["swings"].get<int>(), 3);
  double lowest = 1e9, highest = -1e9;
  for (const auto& b : j["bins"]) {
    lowest = std::min(lowest, b["stiffness_1_s2"].get<double>());
    highest = std::max(highest, b["stiffness_1_s2"].get<double>());
  }
  EXPECT_LT(lowest, 0.5 * 9.81 / 0.89);
  EXPECT_GT(highest, 9.81 / 0.89);
  EXPECT_NE(pab("analyze lip dynamics").out.find("the LIP's g / h = 11.022"), std::string::npos);

  ASSERT_EQ(pab(run + " --out plain").code, 1);
  const auto refused = pab("analyze lip plain");
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("log.trace_dynamics"), std::string::npos) << refused.err;
  EXPECT_EQ(pab("analyze lip nowhere").code, 2);
  // A LIP run has neither the dynamics trace nor a landing split: said so,
  // rather than a hint at log settings that cannot help.
  ASSERT_EQ(pab("run lip-case2 --set steps=20 --out lip -q --no-figures").code, 1);
  for (const char* command : {"analyze lip lip", "analyze landing lip"}) {
    const auto lip = pab(command);
    EXPECT_EQ(lip.code, 2) << command;
    EXPECT_EQ(lip.err.rfind("pab: lip: a backend lip run: ", 0), 0u) << command << lip.err;
    EXPECT_NE(lip.err.find("needs a"), std::string::npos) << command << lip.err;
  }
}

// Over several seeds, median_seed_typical_window_abs_ydot is the median of
// the seeds' own typical four steps and typical_window_abs_ydot the worst,
// each seed run again alone (seed k of a run from seed s is seed s + k).
TEST_F(PabCommand, MedianSeedTypicalWindowIsTheMedianOfTheSeedsRunAlone) {
  const std::string common = " --set steps=20 --set log.trace_every=0 --quiet --no-figures --out ";
  const std::string three = std::string("run case2 --set seeds=3") + common + "three";
  ASSERT_LE(pab(three).code, 1);
  std::vector<double> alone;
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string out = "seed" + std::to_string(seed);
    const std::string alone_run = std::string("run case2 --seed ") + std::to_string(seed) + common + out;
    ASSERT_LE(pab(alone_run).code, 1);
    alone.push_back(
        nlohmann::json::parse(readFile(dir_ / out / "summary.json"))["metrics"]["typical_window_abs_ydot"].get<double>());
  }
  std::sort(alone.begin(), alone.end());
  const auto metrics = nlohmann::json::parse(readFile(dir_ / "three" / "summary.json"))["metrics"];
  EXPECT_DOUBLE_EQ(metrics["median_seed_typical_window_abs_ydot"].get<double>(), alone[1]);
  EXPECT_DOUBLE_EQ(metrics["typical_window_abs_ydot"].get<double>(), alone[2]);
  EXPECT_LT(alone[0], alone[2]);  // the seeds differ, so median and worst are different seeds' values
}

// Which QP the WBDC solved: Mercury's point feet always condense (rho
// eliminated); Valkyrie's passive ankles next to its soles make S_f A N_c
// rank deficient, so it takes the full QP.
TEST_F(PabCommand, SummaryCountsTheWbdcStepsSolvedCondensed) {
  const std::string common = " --set log.trace_every=0 --quiet --no-figures --out ";
  ASSERT_LE(pab("run case2 --set steps=3 --set sim.skip_steps=0" + common + "mercury").code, 1);  // 1: its expect block fails at 3 steps
  ASSERT_LE(pab("run valkyrie-oracle --set steps=1 --set sim.skip_steps=0" + common + "valkyrie").code, 1);
  const auto mercury = nlohmann::json::parse(readFile(dir_ / "mercury" / "summary.json"))["metrics"];
  const auto valkyrie = nlohmann::json::parse(readFile(dir_ / "valkyrie" / "summary.json"))["metrics"];
  EXPECT_GT(mercury["wbdc_solved"].get<double>(), 1000.0);
  EXPECT_EQ(mercury["wbdc_condensed"].get<double>(), mercury["wbdc_solved"].get<double>());
  EXPECT_GT(valkyrie["wbdc_solved"].get<double>(), 1000.0);
  EXPECT_EQ(valkyrie["wbdc_condensed"].get<double>(), 0.0);
}

// The same for case 1's landing error within reach: the median seed's and
// the worst seed's are those of the seeds run alone.
TEST_F(PabCommand, MedianSeedLandingErrorWithinReachIsTheMedianOfTheSeedsRunAlone) {
  const std::string common = " --set log.trace_every=0 --quiet --no-figures --out ";
  ASSERT_LE(pab(std::string("run case1 --set seeds=3") + common + "three").code, 1);
  std::vector<double> alone;
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string out = "seed" + std::to_string(seed);
    ASSERT_LE(pab(std::string("run case1 --seed ") + std::to_string(seed) + common + out).code, 1);
    alone.push_back(nlohmann::json::parse(readFile(dir_ / out / "summary.json"))["metrics"]
                        ["median_landing_error_within_reach"]
                            .get<double>());
  }
  std::sort(alone.begin(), alone.end());
  const auto metrics = nlohmann::json::parse(readFile(dir_ / "three" / "summary.json"))["metrics"];
  EXPECT_DOUBLE_EQ(metrics["median_seed_landing_error_within_reach"].get<double>(), alone[1]);
  EXPECT_DOUBLE_EQ(metrics["median_landing_error_within_reach"].get<double>(), alone[2]);
  EXPECT_LT(alone[0], alone[2]);
}

// The ALIP-state ablations (robots/mercury-alip) hold their expect blocks:
// the oracle's lateral velocity bound well under mercury-oracle's measured 0.20.
TEST_F(PabCommand, AlipAblationsMeetTheirExpectations) {
  const std::pair<const char*, const char*> runs[] = {{"mercury-oracle-alip", "mercury-alip"},
                                                      {"case2-alip", "mercury-alip"},
                                                      {"mercury-oracle-alip-leg-ik", "mercury-alip-leg-ik"}};
  for (const auto& [experiment, robot] : runs) {
    const auto r = pab(std::string("run ") + experiment + " --quiet --no-figures --out " + experiment);
    EXPECT_EQ(r.code, 0) << experiment << "\n" << r.err;
    const auto summary = nlohmann::json::parse(readFile(dir_ / experiment / "summary.json"));
    EXPECT_EQ(summary["robot"], robot) << experiment;
  }
}

// The "19 of 20 seeds (noise and initial perturbation seeds)" over
// mercury-oracle's 200 steps: `experiment`'s 20 seeds, each pushed at the
// release (up to 0.5 N s), at least 19 balance all 200 steps.
class PushedSeeds : public PabCommand {
 protected:
  void expectBalance200Steps(const std::string& experiment) {
    const nlohmann::json summary = passingRunSummary(experiment, "-j2");
    EXPECT_EQ(summary["metrics"]["seeds_run"], 20);
    EXPECT_GE(summary["metrics"]["survival_rate"].get<double>(), 0.95);  // survival: all 200 steps
    EXPECT_EQ(summary["steps"], 200);
  }
};

// With case 2's estimator: each seed its own sensor noise and release push.
// Measured 2026-12-20: 20 of 20.
TEST_F(PushedSeeds, Case2NoiseSeedsPushedAtTheReleaseBalance200Steps) { expectBalance200Steps("case2-pushed-seeds"); }

// With the oracle (the true base state, the encoders' joint angles): each
// seed differs by its release push alone. Measured 2026-12-21: 20 of 20.
TEST_F(PushedSeeds, OracleSeedsPushedAtTheReleaseBalance200Steps) { expectBalance200Steps("mercury-oracle-seeds"); }

// The humanoid ablation with torque-controlled ankles (robots/valkyrie-
// actuated-ankles) walks on the same controller: at least 2 of 8 seeds pushed
// at the release take their 20 steps (measured 2026-12-21: 5 of 8), every
// WBDC solved, and the seeds that walk land near their plans (median 0.031-
// 0.034 m each, measured). One unpushed run would test the luck of its
// rounding: its length ranged 6-71 steps under 1e-14 perturbations
// (docs/humanoids.md).
TEST_F(PabCommand, ValkyrieWithActuatedAnklesWalksTwentyStepsInPushedSeeds) {
  const nlohmann::json summary = passingRunSummary("valkyrie-actuated-ankles-seeds", "-j2 --set log.seeds=8");
  EXPECT_EQ(summary["robot"], "valkyrie-actuated-ankles");
  EXPECT_EQ(summary["metrics"]["seeds_run"], 8);
  EXPECT_GE(summary["metrics"]["survival_rate"].get<double>(), 0.25);
  EXPECT_EQ(summary["metrics"]["wbdc_failures"], 0.0);
  std::map<std::string, std::vector<double>> landing;  // per seed, every step
  const auto rows = readCsv(dir_ / "valkyrie-actuated-ankles-seeds" / "log.csv");
  ASSERT_GT(rows.size(), 1u);
  const std::size_t error = std::find(rows[0].begin(), rows[0].end(), "landing_error [m]") - rows[0].begin();
  ASSERT_LT(error, rows[0].size());
  for (std::size_t i = 1; i < rows.size(); ++i) landing[rows[i][0]].push_back(std::stod(rows[i][error]));
  int walked = 0;
  for (auto& [seed, errors] : landing) {
    if (errors.size() < 20) continue;  // fell
    ++walked;
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    EXPECT_LT(errors[errors.size() / 2], 0.05) << "seed " << seed;  // m, median
  }
  EXPECT_GE(walked, 2);
}

// The swing-leg ablation (robots/mercury-leg-ik) holds case 2's expectations
// but its typical four steps, which experiments/case2-leg-ik.yaml bounds at
// 0.13 m/s (case2-seeds' worst seed) rather than case 2's 0.1.
TEST_F(PabCommand, LegIkSwingAdjustmentAblationMeetsCase2sExpectationsButTheTypicalWindow) {
  const nlohmann::json summary = passingRunSummary("case2-leg-ik");
  EXPECT_EQ(summary["robot"], "mercury-leg-ik");
  EXPECT_EQ(summary["metrics"]["min_steps_completed"], 100.0);
  const auto& verdicts = summary["expectations"];
  const auto window = std::find_if(verdicts.begin(), verdicts.end(), [](const auto& v) {
    return v["key"] == "expect.max_typical_window_lateral_velocity";
  });
  ASSERT_NE(window, verdicts.end());
  EXPECT_EQ((*window)["limit"], 0.13);
}

// The swing-height variant (robots/mercury-low-swing, 6 cm instead of the
// facts' 10): case 2's expectations hold with its typical four steps at the
// paper's 0.1 m/s (seeds 1-20: 0.062-0.089), its servos following a
// smaller swing more closely (RMS joint tracking part, seed 1: 5.0 mm against
// case 2's 9.0; the unfinished swing's is the same, 6.7) and its largest
// landing error half case 2's (0.034 m against 0.072; 2026-12-21).
TEST_F(PabCommand, LowSwingVariantBalancesWithTheTypicalFourStepsWithinThePapersFigure) {
  const nlohmann::json summary = passingRunSummary("case2-low-swing");
  EXPECT_EQ(summary["robot"], "mercury-low-swing");
  EXPECT_EQ(summary["metrics"]["min_steps_completed"], 100.0);
  // (Its typical four steps within 0.1 are the experiment's own expectation.)
  EXPECT_LT(summary["metrics"]["rms_y_error_joint_tracking"].get<double>(), 0.007);  // case 2's: 0.009
  EXPECT_LT(summary["metrics"]["max_landing_error"].get<double>(), 0.05);  // case 2's: 0.072
}

// `pab analyze landing` on a traced run: every analysed step sits in one bin,
// swings end within their 0.33 s, and bad input exits 2 naming what is wrong.
TEST_F(PabCommand, AnalyzeLandingSplitsTheLandingsOfATracedRun) {
  const std::string run =
      "run mercury-oracle --set steps=20 --set log.trace_every=1 --set log.trace_dynamics=true --quiet --no-figures";
  ASSERT_EQ(pab(run + " --out traced").code, 1);  // 20 of the 200 steps the experiment expects
  const auto r = pab("analyze landing traced --skip 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["steps"], 18);  // steps 3-20
  int binned = 0;
  for (const auto& b : j["bins"]) {
    binned += b["steps"].get<int>();
    if (b["steps"].get<int>() == 0) continue;
    EXPECT_GT(b["swing_time_s"].get<double>(), 0.1);
    EXPECT_LE(b["swing_time_s"].get<double>(), 0.33);
    EXPECT_LT(std::abs(b["landed_m"].get<double>()), 0.2);
  }
  EXPECT_EQ(binned, 18);
  const auto table = pab("analyze landing traced");
  EXPECT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("after the first 10"), std::string::npos) << table.out;  // the run's sim.skip_steps

  // The log's split of every planned step adds up to its lateral landing error.
  const auto rows = readCsv(dir_ / "traced" / "log.csv");
  ASSERT_GT(rows.size(), 10u);
  const auto col = [&](const std::string& name) {
    const std::size_t i = std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin();
    EXPECT_LT(i, rows[0].size()) << name;
    return i;
  };
  const std::size_t planned = col("planned_y [m]"), foot = col("foot_y [m]"), base = col("y_error_base_prediction [m]"),
                    estimation = col("y_error_estimation [m]");
  int split = 0;
  for (std::size_t i = 2; i < rows.size(); ++i) {  // step 1 may end before its plan
    double sum = 0.0;
    for (std::size_t k = base; k <= estimation; ++k) sum += std::stod(rows[i][k]);
    EXPECT_NEAR(sum, std::stod(rows[i][planned]) - std::stod(rows[i][foot]), 1e-9) << "step " << rows[i][1];
    // The oracle's base is the true one; its joints are the encoders' (the
    // springs' deflection ignored): measured -3 to +8 mm over 20 steps.
    EXPECT_LT(std::abs(std::stod(rows[i][estimation])), 0.02) << "step " << rows[i][1];
    ++split;
  }
  EXPECT_GE(split, 15);
  // The summary's RMS of each part over the steps after the run's 10 skipped,
  // recomputed from the log's rows.
  const nlohmann::json traced_summary = nlohmann::json::parse(readFile(dir_ / "traced" / "summary.json"));
  const std::size_t step_column = col("step");
  for (std::size_t k = base; k <= estimation; ++k) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (std::stoi(rows[i][step_column]) <= 10) continue;
      const double v = std::stod(rows[i][k]);
      sum += v * v;
      ++n;
    }
    ASSERT_EQ(n, 10);
    std::string name = rows[0][k].substr(0, rows[0][k].find(' '));  // "y_error_tilt [m]" -> "y_error_tilt"
    EXPECT_NEAR(traced_summary["metrics"]["rms_" + name].get<double>(), std::sqrt(sum / n), 1e-12) << name;
  }
  // The landing's target height is the stance foot's as estimated: the last
  // landing's true height (the floor) less the springs' deflection the
  // encoders miss (case 2: 4-7 mm).
  const std::size_t planned_z = col("planned_z [m]"), foot_z = col("foot_z [m]");
  for (std::size_t i = 2; i < rows.size(); ++i) {
    const double target = std::stod(rows[i][planned_z]), floor = std::stod(rows[i - 1][foot_z]);
    EXPECT_LT(target, floor) << "step " << rows[i][1];
    EXPECT_GT(target, floor - 0.01) << "step " << rows[i][1];
  }
  EXPECT_NE(j["bins"][0]["base_prediction_m"], nullptr);

  // Without a trace: the log's split alone.
  ASSERT_EQ(pab("run mercury-oracle --set steps=12 --quiet --no-figures --out untraced").code, 1);
  const auto untraced = pab("analyze landing untraced --skip 2 --json");
  ASSERT_EQ(untraced.code, 0) << untraced.err;
  const auto u = nlohmann::json::parse(untraced.out);
  EXPECT_EQ(u["steps"], 10);
  for (const auto& b : u["bins"]) {
    EXPECT_EQ(b["swing_time_s"], nullptr);
    if (b["steps"].get<int>() > 0) {
      EXPECT_NE(b["joint_tracking_m"], nullptr);
    }
  }
  {  // a log from before the split: its columns up to beyond_reach
    const auto old_rows = readCsv(dir_ / "untraced" / "log.csv");
    std::ofstream old_log(dir_ / "untraced" / "log.csv");
    for (const auto& row : old_rows) {
      const std::size_t keep = std::find(old_rows[0].begin(), old_rows[0].end(), "beyond_reach") - old_rows[0].begin() + 1;
      for (std::size_t k = 0; k < keep && k < row.size(); ++k) old_log << (k ? "," : "") << row[k];
      old_log << "\n";
    }
  }
  const auto nothing = pab("analyze landing untraced");
  EXPECT_EQ(nothing.code, 2);
  EXPECT_NE(nothing.err.find("log.trace_dynamics"), std::string::npos) << nothing.err;
  const auto lip_untraced = pab("analyze lip untraced");  // no trace.csv: the same hint
  EXPECT_EQ(lip_untraced.code, 2);
  EXPECT_NE(lip_untraced.err.find("log.trace_every > 0"), std::string::npos) << lip_untraced.err;
  const auto skipped_all = pab("analyze landing traced --skip 25");  // traced, but no step left
  EXPECT_EQ(skipped_all.code, 2);
  EXPECT_NE(skipped_all.err.find("log.csv has 20 steps"), std::string::npos) << skipped_all.err;
  EXPECT_EQ(pab("analyze landing traced --edges 0.2,0.1").code, 2);
  EXPECT_EQ(pab("analyze landing nowhere").code, 2);
}

TEST_F(PabCommand, FailedExpectationExitsOne) {
  const auto r = pab("run lip-case2 --set expect.max_step=0.01 --out out --no-figures");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("FAIL expect.max_step"), std::string::npos) << r.out;
  const auto summary = nlohmann::json::parse(readFile(dir_ / "out" / "summary.json"));
  EXPECT_EQ(summary["passed"], false);
  bool found = false;
  for (const auto& v : summary["expectations"])
    if (v["key"] == "expect.max_step") {
      found = true;
      EXPECT_EQ(v["passed"], false);
      EXPECT_GT(v["value"].get<double>(), 0.01);
    }
  EXPECT_TRUE(found);
  EXPECT_EQ(nlohmann::json::parse(readFile(dir_ / "out" / "run.json"))["status"], "expectations_failed");
}

// Starts `pab run ARGS --out out --quiet` in the test directory, waits until
// `file` in its run directory exceeds `bytes` (an event, not a time: up to 2
// min on a loaded host), then Ctrl-C; returns the exit status.
int runAndInterrupt(const fs::path& dir, std::vector<std::string> args, const std::string& file, std::uintmax_t bytes) {
  args.insert(args.begin(), {PAB_BINARY, "run"});
  for (const char* a : {"--out", "out", "--quiet"}) args.emplace_back(a);
  const pid_t child = fork();
  if (child < 0) return -1;
  if (child == 0) {
    if (chdir(dir.c_str()) != 0) _exit(99);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(PAB_BINARY, argv.data());
    _exit(98);
  }
  const auto watched = dir / "out" / file;
  for (int i = 0; i < 4800 && !(fs::exists(watched) && fs::file_size(watched) > bytes); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  return status;
}

TEST_F(PabCommand, InterruptLeavesAMarkedDirectoryWithAFlushedLog) {
  // Long enough to be interrupted: 1e5 seeds of 1e4 steps, every seed logged.
  const int status = runAndInterrupt(
      dir_, {"lip-case2", "--set", "seeds=100000", "--set", "steps=10000", "--set", "log.seeds=100000"}, "log.csv",
      100000);
  const auto log = dir_ / "out" / "log.csv";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto record = nlohmann::json::parse(readFile(dir_ / "out" / "run.json"));
  EXPECT_EQ(record["status"], "interrupted");
  const auto summary = nlohmann::json::parse(readFile(dir_ / "out" / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["passed"], false);
  const std::string text = readFile(log);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');  // flushed whole rows
  EXPECT_LT(std::count(text.begin(), text.end(), '\n'), 100000LL * 10000LL);
  // Every row is complete (18 columns).
  const auto last_start = text.rfind('\n', text.size() - 2) + 1;
  const std::string last = text.substr(last_start);
  EXPECT_EQ(std::count(last.begin(), last.end(), ','), 17) << last;
}

// The closed loop interrupted within its first seed: that seed neither
// survived nor fell, so no seed finished and the survival rate is no data
// (it read 0, "every seed failed", before).
TEST_F(PabCommand, InterruptedClosedLoopCountsNoUnfinishedSeed) {
  // A seed's rows reach log.csv when it ends; run.json exists from its start
  // (300 steps take 110 s of simulated time, seconds on any host).
  const int status = runAndInterrupt(dir_, {"case2", "--set", "steps=300", "--set", "log.trace_every=0"}, "run.json", 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto summary = nlohmann::json::parse(readFile(dir_ / "out" / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["metrics"]["seeds_run"], 0.0);
  EXPECT_TRUE(summary["metrics"]["survival_rate"].is_null());
  EXPECT_TRUE(summary["metrics"]["median_landing_error"].is_null());
  // With worker processes (-j2) too: the SIGINT goes to pab's pid alone, as
  // kill or timeout send it, and pab passes it on (the workers would
  // otherwise run all 20 seeds to their end).
  fs::remove_all(dir_ / "out");
  const int jobs_status =
      runAndInterrupt(dir_, {"case2-seeds", "-j2", "--set", "steps=300"}, "run.json", 0);
  ASSERT_TRUE(WIFEXITED(jobs_status));
  EXPECT_EQ(WEXITSTATUS(jobs_status), 130);
  const auto jobs = nlohmann::json::parse(readFile(dir_ / "out" / "summary.json"));
  EXPECT_EQ(jobs["complete"], false);
  EXPECT_LT(jobs["metrics"]["seeds_run"].get<double>(), 20.0);
}

// SIGTERM (kill, timeout, a harness) and SIGHUP (the terminal closed) stop
// a run as Ctrl-C does: exit 130, run.json "interrupted" and naming the
// signal, summary.json written. They ended pab outright before (exit by
// signal 15, run.json left "running", no summary.json).
TEST_F(PabCommand, SigtermAndSighupStopARunAsCtrlCDoes) {
  for (const auto& [signal, name] : {std::pair{SIGTERM, "SIGTERM"}, std::pair{SIGHUP, "SIGHUP"}}) {
    const fs::path out = dir_ / name;
    // 1e5 seeds of 1e4 steps, signalled once run.json says it started.
    const int status = startAndSignal(dir_,
                                      {"run", "lip-case2", "--set", "seeds=100000", "--set", "steps=10000", "--out",
                                       out.string(), "--quiet"},
                                      out / "run.json", signal);
    const std::string printed = readFile(dir_ / "out.txt");
    ASSERT_TRUE(WIFEXITED(status)) << name << " ended pab by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 130) << name << printed;
    const auto record = nlohmann::json::parse(readFile(out / "run.json"));
    EXPECT_EQ(record["status"], "interrupted") << name;
    EXPECT_EQ(record["exit_code"], 130) << name;
    EXPECT_EQ(record["message"], "interrupted (" + std::string(name) + "); log.csv holds the steps done") << name;
    ASSERT_TRUE(fs::exists(out / "summary.json")) << name;
    const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
    EXPECT_EQ(summary["complete"], false) << name;
    EXPECT_EQ(summary["passed"], false) << name;
    const std::string log = readFile(out / "log.csv");
    ASSERT_FALSE(log.empty()) << name;
    EXPECT_EQ(log.back(), '\n') << name;  // flushed whole rows
  }
}

TEST_F(PabCommand, CompareRunsNamedExperimentsAndTabulates) {
  const auto r = pab("compare lip-case1 lip-case2 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| metric"), std::string::npos);
  EXPECT_NE(r.out.find("lip-case1"), std::string::npos);
  EXPECT_NE(r.out.find("analysis_ball_radius"), std::string::npos);
  EXPECT_NE(r.out.find("survival_rate"), std::string::npos);
  int compares = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "results" / "compare")) {
    ++compares;
    EXPECT_TRUE(fs::exists(e.path() / "compare.md"));
    EXPECT_TRUE(fs::exists(e.path() / "figures" / "lateral_phase.png"));
  }
  EXPECT_EQ(compares, 1);
  // An existing run directory is read, not rerun.
  fs::path run;
  for (const auto& e : fs::directory_iterator(dir_ / "results" / "runs")) run = e.path();
  const auto again = pab("compare '" + run.string() + "' --quiet --no-figures");
  EXPECT_EQ(again.code, 0) << again.err;
  // Two runs of one experiment: each column names its directory too (an
  // --out with a trailing slash names the directory itself).
  ASSERT_EQ(pab("run lip-case2 --seed 3 --quiet --no-figures --out s3").code, 0);
  ASSERT_EQ(pab("run lip-case2 --seed 4 --quiet --no-figures --out s4/").code, 0);
  const auto same = pab("compare s3 s4/ --quiet --no-figures");
  EXPECT_EQ(same.code, 0) << same.err;
  EXPECT_NE(same.out.find("| lip-case2 (s3) | lip-case2 (s4) |"), std::string::npos) << same.out;
  // An --out in the way is bad input before anything runs.
  fs::remove_all(dir_ / "results" / "runs");
  const auto taken = pab("compare lip-case1 --quiet --no-figures --out s3");
  EXPECT_EQ(taken.code, 2) << taken.err;
  EXPECT_NE(taken.err.find("output directory exists"), std::string::npos) << taken.err;
  EXPECT_FALSE(fs::exists(dir_ / "results" / "runs"));
  // What is not a run directory is said to be that.
  EXPECT_NE(pab("compare results --quiet").err.find("results: not a run directory (no summary.json)"),
            std::string::npos);
  EXPECT_NE(pab("compare nowhere/run --quiet").err.find("no such run directory or experiment file"),
            std::string::npos);
}

}  // namespace

namespace {

double metric(const fs::path& run, const char* name) {
  return nlohmann::json::parse(readFile(run / "summary.json"))["metrics"][name].get<double>();
}

// Processes whose command line names `text` (a reproduction's children name
// their --out under it).
int processesNaming(const std::string& text) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = readFile(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(text) != std::string::npos && cmdline.find(" reproduce ") == std::string::npos) ++count;
  }
  return count;
}

// Ctrl-C (SIGINT to pab's pid, as kill and timeout send it) during the
// runs: every child is stopped and waited for, the directory says it is not
// complete, pab exits 130.
TEST_F(PabCommand, ReproduceInterruptedStopsItsRunsAndExits130) {
  const fs::path out = dir_ / "repro";
  const int status = startAndSignal(dir_, {"reproduce", "--out", out.string(), "--no-figures", "-j2"},
                                    out / "runs" / "case2-seeds" / "run.json", SIGINT);
  const std::string printed = readFile(dir_ / "out.txt");
  ASSERT_TRUE(WIFEXITED(status)) << printed;
  EXPECT_EQ(WEXITSTATUS(status), 130) << printed;
  EXPECT_NE(printed.find("interrupted"), std::string::npos) << printed;
  EXPECT_EQ(printed.find("pab: error"), std::string::npos) << printed;
  EXPECT_EQ(processesNaming((out / "runs").string()), 0);  // no child left writing
  const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["passed"], false);
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_FALSE(summary["unfinished"].empty());
  const auto record = nlohmann::json::parse(readFile(out / "runs" / "case2-seeds" / "run.json"));
  EXPECT_EQ(record["status"], "interrupted");
}

// An interrupted run's metrics are of the seeds that finished: no "outcome:
// every seed (1) completed its steps" above "interrupted:". Interrupted once
// the progress says a seed finished.
TEST_F(PabCommand, InterruptedRunPrintsNoOutcomeLine) {
  // 4 x 1000 steps (about a minute of work) so the first progress line comes
  // long before the end, however loaded the host.
  const int status = startAndSignal(
      dir_, {"run", "case2", "--set", "seeds=4", "--set", "steps=1000", "-j2", "--no-figures", "--out", "out"},
      dir_ / "out.txt", SIGINT, "/4000),");
  const std::string printed = readFile(dir_ / "out.txt");
  ASSERT_TRUE(WIFEXITED(status)) << printed;
  EXPECT_EQ(WEXITSTATUS(status), 130) << printed;
  EXPECT_NE(printed.find("interrupted: "), std::string::npos) << printed;
  EXPECT_EQ(printed.find("outcome:"), std::string::npos) << printed;
  // Its expectations are listed, not judged: no FAIL for steps it never ran.
  EXPECT_EQ(printed.find("FAIL"), std::string::npos) << printed;
  EXPECT_NE(printed.find("  -    expect.min_steps: min_steps_completed >= 100 (is "), std::string::npos) << printed;
  EXPECT_NE(printed.find("; not judged: interrupted)"), std::string::npos) << printed;
}

}  // namespace

// Extended test: the blind case-2 controller balances on 1 cm OctoMap bumps,
// and the bumps are really under its feet (the touch-down heights spread by
// half a voxel or more there, by the contact's sink only on the floor).
TEST_F(PabCommand, RoughTerrainExperimentBalancesOnTheBumpsUnderItsFeet) {
  // Two of the experiment's four seeds (CI time); `pab run mercury-rough` runs all.
  const auto rough = pab("run mercury-rough --set seeds=2 --jobs 2 --quiet --no-figures --out rough");
  EXPECT_EQ(rough.code, 0) << rough.err;
  EXPECT_EQ(metric(dir_ / "rough", "survival_rate"), 1.0);
  EXPECT_GE(metric(dir_ / "rough", "touchdown_height_range"), 0.004);
  pab("run mercury-rough --set sim.terrain.kind=flat --set seeds=1 --set steps=60 --quiet --no-figures --out flat");
  EXPECT_LT(metric(dir_ / "flat", "touchdown_height_range"), 0.002);
}

// A robot without servo gains collapses during the joint initialisation, so
// the run has no step to compute its statistics from: they are "no data"
// (null in summary.json), every claim on them fails, and compare reads it.
TEST_F(PabCommand, ARunThatFallsBeforeItsFirstStepHasNoDataAndPassesNoClaim) {
  write("limp.yaml", "extends: mercury\nsim:\n  servo: {kp: 0.0, kd: 0.0}\n");
  write("limp-run.yaml", "extends: case2\nrobot: limp.yaml\nsteps: 20\n");
  const auto r = pab("run limp-run.yaml --no-figures --out limp");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("median_landing_error <= 0.015 (is no data)"), std::string::npos) << r.out;
  const auto summary = nlohmann::json::parse(readFile(dir_ / "limp" / "summary.json"));
  EXPECT_EQ(summary["metrics"]["min_steps_completed"], 0.0);
  for (const char* name : {"median_landing_error", "max_abs_ydot", "typical_window_abs_ydot", "max_observation_error",
                           "analysis_ball_radius", "analysis_ball_inside_feasible"})
    EXPECT_TRUE(summary["metrics"][name].is_null()) << name;
  ASSERT_FALSE(summary["expectations"].empty());
  for (const auto& v : summary["expectations"]) EXPECT_FALSE(v["passed"].get<bool>()) << v["key"];
  const auto compared = pab("compare limp --quiet --no-figures");
  EXPECT_EQ(compared.code, 0) << compared.err;
}

// The fall bounds are the robot's: a bound above the start-up's 0.81 m base
// counts a fall on the first tick, the default none before the release, and
// the tilt bound likewise.
TEST_F(PabCommand, FallBoundsComeFromTheRobotFile) {
  write("high.yaml", "extends: mercury\ncontroller:\n  fall: {min_base_height: 0.95}\n");
  write("stiff.yaml", "extends: mercury\ncontroller:\n  fall: {max_tilt: 0.001}\n");
  const std::string run = " --set steps=3 --set sim.skip_steps=0 --no-figures -q --out ";
  ASSERT_LE(pab("run mercury-oracle" + run + "default").code, 1);
  ASSERT_LE(pab("run mercury-oracle --set robot=high.yaml" + run + "high").code, 1);
  ASSERT_LE(pab("run mercury-oracle --set robot=stiff.yaml" + run + "stiff").code, 1);
  const auto metric = [&](const char* dir, const char* name) {
    return nlohmann::json::parse(readFile(dir_ / dir / "summary.json"))["metrics"][name];
  };
  EXPECT_EQ(metric("default", "min_steps_completed"), 3.0);
  EXPECT_EQ(metric("high", "first_fall_step"), 0.0);
  EXPECT_LT(metric("high", "first_fall_time").get<double>(), 0.01);  // s: the first tick
  EXPECT_EQ(metric("stiff", "first_fall_step"), 0.0);  // a start-up tilt of 1 mrad
}

// first_fall_step / first_fall_time are the seed that fell earliest, not the
// first seed in order that fell: with a random release push (sim.release_push),
// seed 1 falls at step 10 and seed 2, run after it, at step 4 (each run alone).
TEST_F(PabCommand, FirstFallIsTheEarliestFallOverTheSeeds) {
  const std::string push = " --set sim.release_push.impulse=15 --set sim.release_push.duration=0.1"
                           " --set log.trace_every=0 --quiet --no-figures --out ";
  ASSERT_LE(pab("run case1 --seed 1 --set seeds=2 --jobs 2" + push + "both").code, 1);
  ASSERT_LE(pab("run case1 --seed 1" + push + "seed1").code, 1);
  ASSERT_LE(pab("run case1 --seed 2" + push + "seed2").code, 1);
  const auto metrics = [&](const char* dir) {
    return nlohmann::json::parse(readFile(dir_ / dir / "summary.json"))["metrics"];
  };
  const auto both = metrics("both"), first = metrics("seed1"), second = metrics("seed2");
  ASSERT_GT(first["first_fall_time"].get<double>(), second["first_fall_time"].get<double>())
      << "the second seed must fall first for this test to mean anything";
  ASSERT_GT(second["first_fall_time"].get<double>(), 0.0);
  EXPECT_EQ(both["first_fall_time"], second["first_fall_time"]);
  EXPECT_EQ(both["first_fall_step"], second["first_fall_step"]);
  EXPECT_EQ(both["first_fall_step"], both["min_fall_step"]);
  EXPECT_EQ(both["max_fall_step"], first["first_fall_step"]);
}

// sim.hold_base: the start-up's spring keeps the base in x-y after the
// release. Case 1, which falls at step 4 released, steps 20 times held, its
// base within a few cm of where the spring holds it.
TEST_F(PabCommand, HeldBaseStepsWhereTheReleasedRobotFalls) {
  ASSERT_LE(pab("run case1 --set steps=20 --set sim.hold_base=true --no-figures -q --out held").code, 1);
  const auto m = nlohmann::json::parse(readFile(dir_ / "held" / "summary.json"))["metrics"];
  EXPECT_EQ(m["min_steps_completed"], 20.0);
  EXPECT_EQ(m["first_fall_step"], -1.0);
  EXPECT_LT(m["max_abs_y"].get<double>(), 0.03);  // m (measured 0.014; released: 0.73 by the fall)
}

// The closed loop's Fig. 7(b) statistic, recomputed from log.csv: the true
// lateral velocity at the switches after sim.skip_steps, the largest of every
// four consecutive ones, their lower median; and the maximum beside it.
TEST_F(PabCommand, TypicalFourStepWindowFollowsFromTheLog) {
  const auto r = pab("run case2 --set steps=30 --set log.trace_every=0 --quiet --no-figures --out c2");
  ASSERT_LE(r.code, 1) << r.err;
  std::ifstream log(dir_ / "c2" / "log.csv");
  std::string line;
  std::getline(log, line);
  ASSERT_NE(line.find(",com_vy [m/s],"), std::string::npos) << line;
  std::vector<double> abs_vy;
  while (std::getline(log, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    if (v[1] > 10) abs_vy.push_back(std::abs(v[12]));  // step, com_vy
  }
  ASSERT_EQ(abs_vy.size(), 20u);
  std::vector<double> peaks;
  for (std::size_t i = 0; i + 4 <= abs_vy.size(); ++i)
    peaks.push_back(*std::max_element(abs_vy.begin() + i, abs_vy.begin() + i + 4));
  std::sort(peaks.begin(), peaks.end());
  ASSERT_EQ(peaks.size() % 2, 1u);  // 17 windows: the middle one is the median
  const auto summary = nlohmann::json::parse(readFile(dir_ / "c2" / "summary.json"));
  EXPECT_DOUBLE_EQ(summary["metrics"]["typical_window_abs_ydot"].get<double>(), peaks[peaks.size() / 2]);
  EXPECT_DOUBLE_EQ(summary["metrics"]["max_abs_ydot"].get<double>(),
                   *std::max_element(abs_vy.begin(), abs_vy.end()));
}

// The same statistics of the continuous phase path (Fig. 7(b)): the true base
// at every tick, from a trace of every tick, each step from the touch-down
// before it to its own (log.csv's touch-down times), and the state it ended
// in, its switch sample (log.csv's com_vy: the tick after the touch-down,
// which the trace has as the next step's first row).
TEST_F(PabCommand, PhasePathAtEveryTickFollowsFromTheTrace) {
  const auto r = pab("run case2 --set steps=30 --set log.trace_every=1 --quiet --no-figures --out c2");
  ASSERT_LE(r.code, 1) << r.err;
  std::vector<double> touchdowns, step_peaks;  // log.csv: t [s] of steps 1, 2, ...; |com_vy| [m/s]
  const auto log = readCsv(dir_ / "c2" / "log.csv");
  const auto com_vy_column = std::find(log[0].begin(), log[0].end(), "com_vy [m/s]") - log[0].begin();
  ASSERT_LT(com_vy_column, static_cast<long>(log[0].size()));
  for (const auto& row : log)
    if (row[0] != "seed") {
      touchdowns.push_back(std::stod(row[2]));
      step_peaks.push_back(std::abs(std::stod(row[static_cast<std::size_t>(com_vy_column)])));
    }
  ASSERT_EQ(touchdowns.size(), 30u);
  const auto trace = readCsv(dir_ / "c2" / "trace.csv");
  const auto vy_column = std::find(trace[0].begin(), trace[0].end(), "vy [m/s]") - trace[0].begin();  // true base
  ASSERT_LT(vy_column, static_cast<long>(trace[0].size()));
  for (const auto& row : trace) {
    if (row[0] == "seed") continue;
    const double t = std::stod(row[1]), vy = std::abs(std::stod(row[static_cast<std::size_t>(vy_column)]));
    const auto step = std::lower_bound(touchdowns.begin(), touchdowns.end(), t) - touchdowns.begin();
    if (t >= 4.5 && step < static_cast<long>(touchdowns.size())) step_peaks[static_cast<std::size_t>(step)] =
        std::max(step_peaks[static_cast<std::size_t>(step)], vy);  // 4.5 s: the release (facts)
  }
  const std::vector<double> walking(step_peaks.begin() + 10, step_peaks.end());  // after sim.skip_steps
  std::vector<double> windows;
  for (std::size_t i = 0; i + 4 <= walking.size(); ++i)
    windows.push_back(*std::max_element(walking.begin() + i, walking.begin() + i + 4));
  std::sort(windows.begin(), windows.end());
  const auto m = nlohmann::json::parse(readFile(dir_ / "c2" / "summary.json"))["metrics"];
  EXPECT_NEAR(m["max_abs_ydot_ticks"].get<double>(), *std::max_element(walking.begin(), walking.end()), 1e-12);
  ASSERT_EQ(windows.size() % 2, 1u);  // 17 windows: the middle one is the median
  EXPECT_NEAR(m["typical_window_abs_ydot_ticks"].get<double>(), windows[windows.size() / 2], 1e-12);
  // Between the switches the base moves faster than at them.
  EXPECT_GE(m["max_abs_ydot_ticks"].get<double>(), m["max_abs_ydot"].get<double>());
  EXPECT_GE(m["typical_window_abs_ydot_ticks"].get<double>(), m["typical_window_abs_ydot"].get<double>());
}

// The every-tick path holds the switch samples, so it is never below them,
// also when the largest velocity is a switch's: case 1's, at the last
// touch-downs before its fall (before the every-tick path took each switch
// sample as the next step's first tick only, and case 1 read 1.2175 m/s
// against 1.2189 at the switches). min_peak_abs_ydot (the peak through all
// completed steps, the skipped ones too) is not below them either.
TEST_F(PabCommand, PhasePathAtEveryTickCoversTheSwitchSamples) {
  ASSERT_LE(pab("run case1 --set log.trace_every=0 --quiet --no-figures --out c1").code, 1);
  const auto m = nlohmann::json::parse(readFile(dir_ / "c1" / "summary.json"))["metrics"];
  ASSERT_GE(m["first_fall_step"].get<double>(), 0.0);  // the fall this is about
  EXPECT_GE(m["max_abs_ydot_ticks"].get<double>(), m["max_abs_ydot"].get<double>());
  EXPECT_GE(m["min_peak_abs_ydot"].get<double>(), m["max_abs_ydot"].get<double>());
}

// Fig. 6(a)'s kinematics-only CoM: the controller's model on the encoders'
// joints puts the CoM where the simulator's bodies put it, relative to the
// base, up to the model mismatch: the simulated body's CoM sits 0.02347 m
// further back (robots/mercury), which moves the whole-body CoM by
// 8 kg / 20.2752 kg of it. The base itself differs by the estimation error.
TEST_F(PabCommand, KinematicCoMKeepsTheSimulatedCoMsOffsetFromTheBase) {
  const auto r = pab("run case2 --set steps=4 --set sim.skip_steps=0 --set log.trace_dynamics=true --quiet --no-figures --out c2");
  ASSERT_EQ(r.code, 1) << r.err;  // 4 of the 100 steps the experiment expects
  const auto trace = readCsv(dir_ / "c2" / "trace.csv");
  const auto column = [&](const std::string& name) {
    const auto it = std::find(trace[0].begin(), trace[0].end(), name + " [m]");
    EXPECT_NE(it, trace[0].end()) << name;
    return static_cast<std::size_t>(it - trace[0].begin());
  };
  const double expected[3] = {8.0 * 0.02347 / 20.2752, 0.0, 0.0};  // [m] model CoM minus simulated CoM
  double worst[3] = {0.0, 0.0, 0.0};
  int rows = 0;
  for (std::size_t i = 1; i < trace.size(); ++i) {
    if (std::stod(trace[i][1]) < 4.5) continue;  // the release (facts): walking from here
    ++rows;
    for (int a = 0; a < 3; ++a) {
      const std::string axis(1, "xyz"[a]);
      const auto value = [&](const std::string& name) { return std::stod(trace[i][column(name)]); };
      const double model_offset = value("kin_com_" + axis) - value("kin_" + axis);
      const double simulated_offset = value("com_" + axis) - value(axis);
      worst[a] = std::max(worst[a], std::abs(model_offset - simulated_offset - expected[a]));
    }
  }
  EXPECT_GT(rows, 200);  // four steps at 250 Hz
  for (double w : worst) EXPECT_LT(w, 2e-3);  // m: body pitch and the SEA springs' deflection; 1.3 mm measured
}

TEST_F(PabCommand, TerrainCommandWritesTheMapThatARunReadsBack) {
  ASSERT_EQ(pab("terrain mercury-rough --out map.bt").code, 0);
  EXPECT_EQ(pab("terrain mercury-rough --out map.bt").code, 2);  // never overwritten
  EXPECT_EQ(pab("terrain case2 --out flat.bt").code, 2);         // flat: no map
  EXPECT_FALSE(fs::exists(dir_ / "flat.bt"));
  const std::string run = "run mercury-rough --set seeds=1 --set steps=20 --quiet --no-figures";
  pab(run + " --out generated");
  pab(run + " --set sim.terrain.kind=file --set sim.terrain.file=map.bt --out from-file");
  const std::string log = readFile(dir_ / "generated" / "log.csv");
  EXPECT_FALSE(log.empty());
  EXPECT_EQ(readFile(dir_ / "from-file" / "log.csv"), log);
  // A map named in an experiment file is found beside it, from any directory,
  // and shown as an absolute path (so the shown experiment runs anywhere).
  fs::create_directories(dir_ / "maps");
  fs::rename(dir_ / "map.bt", dir_ / "maps" / "map.bt");
  write("maps/on-map.yaml", "extends: mercury-rough\nsim:\n  terrain: {kind: file, file: map.bt}\n");
  fs::create_directories(dir_ / "elsewhere");
  const auto shown = pab("show maps/on-map.yaml");
  ASSERT_EQ(shown.code, 0) << shown.err;
  EXPECT_NE(shown.out.find("file: " + (dir_ / "maps" / "map.bt").string()), std::string::npos) << shown.out;
  write("elsewhere/shown.yaml", shown.out);
  const auto from_elsewhere = pab("run elsewhere/shown.yaml --set seeds=1 --set steps=20 --quiet --no-figures --out shown-run");
  EXPECT_LE(from_elsewhere.code, 1) << from_elsewhere.err;
  EXPECT_EQ(readFile(dir_ / "shown-run" / "log.csv"), log);
}

TEST_F(PabCommand, BadTerrainIsRefusedAtItsLineBeforeAnyRun) {
  write("no-file.yaml", "extends: mercury-rough\nsim:\n  terrain:\n    kind: file\n");
  write("tile.yaml", "extends: mercury-rough\nsim:\n  terrain:\n    tile: 0.105\n");
  write("foreign.yaml", "extends: mercury-rough\nsim:\n  terrain:\n    kind: file\n    file: tile.yaml\n");
  for (const char* file : {"no-file.yaml", "tile.yaml", "foreign.yaml"}) {
    const auto r = pab(std::string("run ") + file + " --out out");
    EXPECT_EQ(r.code, 2) << file;
    EXPECT_NE(r.err.find(std::string(file) + ":"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("ERROR"), std::string::npos) << "OctoMap's own chatter: " << r.err;
    EXPECT_TRUE(nothingWritten()) << file;
  }
}

// sim.terrain_aware hands the map to the controller: on bumps the landings
// (planned heights, hence the whole run) change; on the flat floor there is
// no map and the run is the blind one to the byte.
TEST_F(PabCommand, TerrainAwareControllerPlansOnTheMapAndIsBlindWithoutOne) {
  const std::string run = "run mercury-rough --set seeds=1 --set steps=20 --set sim.terrain.max_height=0.03 --quiet --no-figures";
  // Runs are deterministic (the flat pair below is byte-identical), so a
  // difference on the bumps is the map reaching the plans.
  ASSERT_LE(pab(run + " --out blind").code, 1);
  ASSERT_LE(pab(run + " --set sim.terrain_aware=true --out aware").code, 1);
  EXPECT_FALSE(readFile(dir_ / "blind" / "log.csv").empty());
  EXPECT_NE(readFile(dir_ / "aware" / "log.csv"), readFile(dir_ / "blind" / "log.csv"));
  const std::string flat = run + " --set sim.terrain.kind=flat";
  ASSERT_LE(pab(flat + " --out flat-blind").code, 1);
  ASSERT_LE(pab(flat + " --set sim.terrain_aware=true --out flat-aware").code, 1);
  EXPECT_EQ(readFile(dir_ / "flat-aware" / "log.csv"), readFile(dir_ / "flat-blind" / "log.csv"));
}
