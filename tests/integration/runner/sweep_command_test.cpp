// `pab sweep` as a user runs it: every grid point a run that `pab run` gives
// alike, one table of them, nothing written for bad input.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pab_fixture.hpp"

using namespace pab_test;

namespace {

nlohmann::json metricsOf(const fs::path& run) {
  return nlohmann::json::parse(readFile(run / "summary.json"))["metrics"];
}

class PabSweep : public PabCommand {};

TEST_F(PabSweep, RunsEveryGridPointAsPabRunWouldAndTabulatesTheirSummaries) {
  const std::string common = " --set seeds=4 --set steps=200 --no-figures";
  const auto r = pab("sweep lip-case2 --vary 'noise.eta_max=[0.015, 0.045]' --vary noise.delta_max=0.002:0.03:2" +
                     common + " --out sw");
  const fs::path sw = dir_ / "sw";
  const auto csv = readCsv(sw / "sweep.csv");
  ASSERT_EQ(csv.size(), 5u) << r.err;
  const std::vector<std::string>& header = csv[0];
  ASSERT_GE(header.size(), 6u);
  EXPECT_EQ(header[1], "noise.eta_max");
  EXPECT_EQ(header[2], "noise.delta_max");
  // The last axis varies fastest.
  const std::vector<std::pair<std::string, std::string>> expected{
      {"0.015", "0.002"}, {"0.015", "0.03"}, {"0.045", "0.002"}, {"0.045", "0.03"}};
  bool all_passed = true;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& row = csv[i + 1];
    ASSERT_EQ(row.size(), header.size()) << i;
    EXPECT_EQ(row[1], expected[i].first);
    EXPECT_EQ(row[2], expected[i].second);
    const fs::path point = sw / row[4];
    const std::string shown = readFile(point / "experiment.yaml");
    EXPECT_NE(shown.find("eta_max: " + expected[i].first), std::string::npos) << shown;
    EXPECT_NE(shown.find("delta_max: " + expected[i].second), std::string::npos) << shown;
    // Every metric column is the point's summary.json.
    const auto metrics = metricsOf(point);
    for (std::size_t c = 5; c < header.size(); ++c) {
      if (metrics[header[c]].is_null()) {
        EXPECT_EQ(row[c], "") << header[c];
        continue;
      }
      EXPECT_DOUBLE_EQ(std::stod(row[c]), metrics[header[c]].get<double>()) << header[c];
    }
    all_passed = all_passed && nlohmann::json::parse(readFile(point / "summary.json"))["passed"].get<bool>();
  }
  EXPECT_EQ(r.code, all_passed ? 0 : 1) << r.err;
  EXPECT_NE(r.out.find("| point | noise.eta_max | noise.delta_max | status"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(sw / "sweep.md"));
  // lip-case2 expects 1000 steps of every seed: the table names what failed.
  EXPECT_NE(r.out.find("| expectations_failed: min_steps"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("sweep [4/4] noise.eta_max=0.045, noise.delta_max=0.03"), std::string::npos) << r.err;

  // Point 3 is the run `pab run` makes of the same keys.
  ASSERT_LE(pab("run lip-case2 --set noise.eta_max=0.045 --set noise.delta_max=0.002 --out direct -q" + common).code, 1);
  EXPECT_EQ(metricsOf(dir_ / "direct"), metricsOf(sw / "points" / "03"));
}

TEST_F(PabSweep, SweptRobotKeysRunFromAFileThatReproducesThePoint) {
  const std::string common = " --set seeds=3 --set steps=100 --no-figures -q";
  const auto r = pab("sweep lip-case2 --vary-robot 'timing.swing=[0.3, 0.36]' --out sw" + common);
  ASSERT_LE(r.code, 1) << r.err;
  const fs::path sw = dir_ / "sw";
  const std::string robot = readFile(sw / "robots" / "02.yaml");
  EXPECT_NE(robot.find("extends: \"mercury\""), std::string::npos) << robot;
  EXPECT_NE(robot.find("swing: 0.36"), std::string::npos) << robot;
  EXPECT_NE(r.out.find("robot:timing.swing"), std::string::npos) << r.out;
  // The LIP's step period defaults to the robot's swing time: the same run
  // set on the experiment instead.
  ASSERT_LE(pab("run lip-case2 --set lip.step_period=0.36 --out direct" + common).code, 1);
  EXPECT_EQ(metricsOf(dir_ / "direct"), metricsOf(sw / "points" / "02"));
  EXPECT_NE(metricsOf(sw / "points" / "01"), metricsOf(sw / "points" / "02"));
  // The point's experiment.yaml names the robot file recorded beside it: it
  // runs again from anywhere.
  fs::create_directories(dir_ / "elsewhere");
  ASSERT_LE(pab("run '" + (sw / "points" / "02" / "experiment.yaml").string() + "' --out elsewhere/again -q --no-figures").code, 1);
  EXPECT_EQ(metricsOf(dir_ / "elsewhere" / "again"), metricsOf(sw / "points" / "02"));

  // Keys that move together: one point per pair, both in the point's robot file.
  ASSERT_LE(pab("sweep lip-case2 --vary-robot 'timing.swing,planner.kappa=[[0.3, [0.12, 0.09]], [0.36, [0.2, 0.2]]]'"
                " --out zipped" + common).code, 1);
  EXPECT_EQ(readCsv(dir_ / "zipped" / "sweep.csv").size(), 3u);
  const std::string zipped = readFile(dir_ / "zipped" / "robots" / "02.yaml");
  EXPECT_NE(zipped.find("swing: 0.36"), std::string::npos) << zipped;
  EXPECT_NE(zipped.find("kappa: [0.2, 0.2]"), std::string::npos) << zipped;
}

TEST_F(PabSweep, ClosedLoopPointsShowTheMetricsAskedForAndRunTwoAtATimeAlike) {
  const std::string sweep = "sweep case2 --vary 'sim.swing_adjustment=[true, false]' --set steps=12 "
                            "--set sim.skip_steps=2 --metrics min_steps_completed,median_landing_error --no-figures";
  const auto r = pab(sweep + " --out one -q");
  ASSERT_LE(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("| point | sim.swing_adjustment | status"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| min_steps_completed | median_landing_error |\n"), std::string::npos) << r.out;
  EXPECT_EQ(readCsv(dir_ / "one" / "sweep.csv").size(), 3u);
  // One seed per point: -j2 runs the two points at once, in two processes,
  // with the same bytes.
  const auto two = pab(sweep + " --out two -j2");
  EXPECT_EQ(two.code, r.code) << two.err;
  EXPECT_EQ(two.out.substr(0, two.out.find("written:")), r.out);
  EXPECT_NE(two.err.find("sweep [2/2] sim.swing_adjustment=false"), std::string::npos) << two.err;
  for (const char* point : {"01", "02"}) {
    EXPECT_EQ(readFile(dir_ / "two" / "points" / point / "summary.json"),
              readFile(dir_ / "one" / "points" / point / "summary.json")) << point;
    EXPECT_EQ(readFile(dir_ / "two" / "points" / point / "log.csv"), readFile(dir_ / "one" / "points" / point / "log.csv"));
  }
  EXPECT_EQ(readFile(dir_ / "two" / "sweep.csv"), readFile(dir_ / "one" / "sweep.csv"));
}

// The paper's analysis as a sufficient condition (Sec. IV-B): over a grid of
// error bounds, with the errors at the bounds (the worst case it bounds),
// every point whose Eq. 30 ball lies inside the feasible set balances every
// seed for 1000 steps, and the grid reaches past it to points that fall.
TEST_F(PabSweep, Eq30BallInsideMeansEverySeedBalancesUnderErrorsAtTheBounds) {
  const auto r = pab("sweep eq30-sufficiency --no-figures -q --out sw");  // sweeps/eq30-sufficiency.yaml
  ASSERT_LE(r.code, 1) << r.err;
  const auto csv = readCsv(dir_ / "sw" / "sweep.csv");
  ASSERT_EQ(csv.size(), 21u);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(csv[0].begin(), csv[0].end(), name);
    EXPECT_NE(it, csv[0].end()) << name;
    return static_cast<std::size_t>(it - csv[0].begin());
  };
  const std::size_t inside = column("analysis_ball_inside_feasible"), survival = column("survival_rate");
  int certified = 0, falling = 0;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const bool in = std::stod(csv[i][inside]) == 1.0;
    const double rate = std::stod(csv[i][survival]);
    if (in) {
      ++certified;
      EXPECT_EQ(rate, 1.0) << "point " << csv[i][0] << ": certified, but seeds fell";
    } else if (rate < 1.0) {
      ++falling;
    }
  }
  EXPECT_GE(certified, 4);
  EXPECT_GE(falling, 10);
}

TEST_F(PabSweep, FiguresPlotEachMetricOverTheFirstAxisOneCurvePerOtherValue) {
  ASSERT_LE(pab("sweep lip-case2 --vary 'noise.eta_max=[0, 0.045]' --vary 'noise.delta_max=[0, 0.03]' --set seeds=5 "
                "--set steps=100 --metrics survival_rate,max_abs_ydot -q --out sw").code, 1);
  const fs::path figures = dir_ / "sw" / "figures";
  EXPECT_TRUE(fs::exists(figures / "survival_rate.png"));
  EXPECT_TRUE(fs::exists(figures / "max_abs_ydot.png"));
  // The plotted data: one block per delta_max, eta_max against the metric,
  // the same numbers as sweep.csv (points 1, 3 for delta 0; 2, 4 for 0.03).
  const auto csv = readCsv(dir_ / "sw" / "sweep.csv");
  const std::size_t survival = static_cast<std::size_t>(
      std::find(csv[0].begin(), csv[0].end(), "survival_rate") - csv[0].begin());
  std::ifstream data(figures / "survival_rate.dat");
  std::vector<std::vector<std::string>> blocks(1);
  for (std::string line; std::getline(data, line);) {
    if (line.empty() || line[0] == '#') {
      if (line.empty() && !blocks.back().empty()) blocks.emplace_back();
      continue;
    }
    blocks.back().push_back(line);
  }
  if (blocks.back().empty()) blocks.pop_back();
  ASSERT_EQ(blocks.size(), 2u);
  const auto row = [&](int point) { return csv[static_cast<std::size_t>(point)]; };
  EXPECT_EQ(blocks[0], (std::vector<std::string>{"0 " + row(1)[survival], "0.045 " + row(3)[survival]}));
  EXPECT_EQ(blocks[1], (std::vector<std::string>{"0 " + row(2)[survival], "0.045 " + row(4)[survival]}));
  // A first axis of names has no figures.
  ASSERT_LE(pab("sweep lip-case2 --vary 'robot=[mercury, mercury-leg-ik]' --set seeds=2 --set steps=50 -q --out names").code, 1);
  EXPECT_FALSE(fs::exists(dir_ / "names" / "figures"));
}

TEST_F(PabSweep, AMetricWithoutAValueAtAnyPointGetsNoFigureAndIsNamed) {
  // Case 1 falls at step 4, statistics from step 5 or 6: no landing error
  // anywhere. gnuplot would stop at that plot and lose the figures after it.
  const auto r = pab("sweep case1 --vary 'sim.skip_steps=[4, 5]' --set steps=6 "
                     "--metrics median_landing_error,min_steps_completed --out sw");
  ASSERT_LE(r.code, 1) << r.err;
  const fs::path figures = dir_ / "sw" / "figures";
  EXPECT_TRUE(fs::exists(figures / "min_steps_completed.png"));
  EXPECT_FALSE(fs::exists(figures / "median_landing_error.png"));
  EXPECT_FALSE(fs::exists(figures / "median_landing_error.dat"));
  EXPECT_NE(r.out.find("no figure for median_landing_error: no point has a value"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("gnuplot failed"), std::string::npos) << r.err;
}

TEST_F(PabSweep, NamedSweepRunsFromAnywhereAsItsCommandLineWould) {
  const auto list = pab("list");
  const auto sweeps = list.out.find("Sweeps (pab sweep NAME):\n");
  ASSERT_NE(sweeps, std::string::npos) << list.out;
  EXPECT_LT(sweeps, list.out.find("\n  eq30-sufficiency ")) << list.out;
  EXPECT_GT(list.out.find("Robots:"), list.out.find("\n  eq30-sufficiency ")) << list.out;
  const std::string less = " --set seeds=5 --set steps=100 --no-figures -q";
  ASSERT_EQ(pab("sweep eq30-sufficiency --out named" + less).code, 0);  // its expectations unset (~)
  ASSERT_LE(pab("sweep lip-case2 --vary noise.delta_max=0:0.03:4 --vary noise.eta_max=0:0.06:5 "
                "--set noise.distribution=extreme --set log.seeds=0 --set expect.min_steps=~ "
                "--set expect.min_survival_rate=~ --set expect.max_lateral_velocity=~ "
                "--set expect.ball_inside_feasible=null --metrics survival_rate,"
                "analysis_ball_inside_feasible,analysis_ball_radius,max_abs_ydot --out typed" + less).code, 1);
  EXPECT_EQ(readFile(dir_ / "named" / "sweep.csv"), readFile(dir_ / "typed" / "sweep.csv"));
  EXPECT_EQ(readCsv(dir_ / "named" / "sweep.csv").size(), 21u);

  // A sweep file on disk: its experiment relative to it, more --vary on the
  // command line.
  fs::create_directories(dir_ / "mine");
  write("mine/exp.yaml", "extends: lip-case2\nseeds: 3\nsteps: 50\n");
  write("mine/sweep.yaml", "description: mine\nexperiment: exp.yaml\nvary:\n  noise.eta_max: [0, 0.03]\n");
  const auto r = pab("sweep mine/sweep.yaml --vary 'noise.delta_max=[0, 0.01]' --no-figures -q --out own");
  ASSERT_LE(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("| point | noise.eta_max | noise.delta_max |"), std::string::npos) << r.out;
  EXPECT_EQ(readCsv(dir_ / "own" / "sweep.csv").size(), 5u);
}

TEST_F(PabSweep, SweepFileErrorsNameTheirLine) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"description: x\nexperiment: lip-case2\nvary:\n  noise.eta_max: [0]\nmetrix: [a]\n",
       "bad.yaml:5:1: unknown key 'metrix' in a sweep file (did you mean 'metrics'?)"},
      {"description: x\nexperiment: lip-case2\nvary:\n  noise.eta_max: 0.1\n", "bad.yaml:4:18: vary.noise.eta_max"},
      {"description: x\nexperiment: lip-case2\nvary:\n  noise.eta: [0]\n", "bad.yaml:4:3: vary noise.eta=0: unknown key"},
      {"description: x\nexperiment: lip-case2\nvary:\n  noise.eta_max: [0]\nset:\n  noise.distribution: worst\n",
       "bad.yaml:6:3: set noise.distribution=worst"},
      {"description: x\nexperiment: lip-case2\nvary_robot:\n  timing.swing: [-1]\n",
       "bad.yaml:4:3: vary_robot timing.swing=-1"},
      {"experiment: lip-case2\nvary:\n  noise.eta_max: [0]\n", "bad.yaml:1:1: a sweep file needs `description:`"},
      // A syntax error is the message, not the "nothing to sweep" that
      // would follow from reading the file as no sweep at all.
      {"description: x\nexperiment: lip-case2\nvary:\n  noise.eta_max: [0.01, 0.02\n",
       "bad.yaml:5:1: YAML syntax error"},
      {"description: x\nexperiment: {lip-case2\n", "bad.yaml:3:1: YAML syntax error"},
  };
  for (const auto& [text, message] : cases) {
    write("bad.yaml", text);
    const auto r = pab("sweep bad.yaml --out out -q");
    EXPECT_EQ(r.code, 2) << text;
    EXPECT_NE(r.err.find(message), std::string::npos) << text << r.err;
    EXPECT_TRUE(nothingWritten()) << text;
  }
}

// A point's robot file with two bad values: both errors at the sweep file's
// line that swept them, none at the scratch file the point was written to.
TEST_F(PabSweep, EveryErrorOfASweptRobotValueNamesTheSweepFile) {
  write("two.yaml",
        "description: x\nexperiment: case2\nvary_robot:\n  \"sim.contact.sole,sim.contact.stiffness\": [[pach, -1]]\n");
  const auto r = pab("sweep two.yaml --out out -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("pab: two.yaml:4:3: vary_robot sim.contact.sole=pach sim.contact.stiffness=-1: unknown value "
                       "'pach' for sim.contact.sole"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("\npab: two.yaml:4:3: vary_robot sim.contact.sole=pach sim.contact.stiffness=-1: "
                       "sim.contact.stiffness = -1 N/m is out of range"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("pab-sweep-"), std::string::npos) << r.err;  // the scratch directory
  EXPECT_TRUE(nothingWritten());
}

// One process or two, a point that throws while it runs (here: its log.csv
// past the file size limit, so the write fails) is a failed row, and the
// sweep goes on to its tables.
TEST_F(PabSweep, APointThatFailsIsRecordedAndTheSweepGoesOnWithOrWithoutJobs) {
  const auto sweep = [&](const std::string& jobs, const std::string& out) {
    const std::string cmd = "cd '" + dir_.string() + "' && (trap '' XFSZ; ulimit -f 400; '" PAB_BINARY
                            "' sweep lip-case2 --vary 'steps=[10, 40000, 20]' --set seeds=1 --set log.seeds=1 "
                            "--no-figures -q --out " + out + " " + jobs + ") >stdout.txt 2>stderr.txt";
    const int status = std::system(cmd.c_str());
    return std::pair{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(dir_ / "stderr.txt")};
  };
  for (const std::string jobs : {"-j1", "-j2"}) {
    const auto [code, err] = sweep(jobs, "sw" + jobs);
    EXPECT_EQ(code, 1) << jobs << err;  // lip-case2 expects 1000 steps: no point passes
    EXPECT_NE(err.find("pab: sweep point 2: cannot write sw" + jobs + "/points/02/log.csv: File too large"),
              std::string::npos)
        << jobs << err;
    const auto csv = readCsv(dir_ / ("sw" + jobs) / "sweep.csv");
    ASSERT_EQ(csv.size(), 4u) << jobs << err;
    EXPECT_EQ(csv[1][2], "expectations_failed") << jobs;
    EXPECT_EQ(csv[2][2], "failed") << jobs;
    EXPECT_EQ(csv[3][2], "expectations_failed") << jobs;  // the point after the failed one ran
    // The table says why, as the point's run.json does.
    EXPECT_NE(readFile(dir_ / ("sw" + jobs) / "sweep.md")
                  .find("| 2     | 40000 | failed: cannot write sw" + jobs + "/points/02/log.csv: File too large"),
              std::string::npos)
        << jobs << readFile(dir_ / ("sw" + jobs) / "sweep.md");
  }
  EXPECT_EQ(readFile(dir_ / "sw-j1" / "sweep.csv"), readFile(dir_ / "sw-j2" / "sweep.csv"));
}

// SIGTERM to the sweep's pid alone (kill, timeout) stops it as Ctrl-C does,
// in one process or two: the points running are stopped (the children of
// -j2 are passed the stop; they ran on before), none starts after, each
// point's run.json says interrupted, the tables are written, exit 130.
TEST_F(PabSweep, SigtermStopsTheSweepAndItsRunningPoints) {
  for (const std::string jobs : {"-j1", "-j2"}) {
    const fs::path out = dir_ / ("sw" + jobs);
    // Points of 1e5 seeds of 1e4 steps: far longer than the wait below.
    const int status = startAndSignal(
        dir_,
        {"sweep", "lip-case2", "--vary", "seed=[1, 2, 3]", "--set", "seeds=100000", "--set", "steps=10000", "--set",
         "log.seeds=1", "--no-figures", "-q", "--out", out.string(), jobs},
        out / "points" / "01" / "run.json", SIGTERM);
    const std::string printed = readFile(dir_ / "out.txt");
    ASSERT_TRUE(WIFEXITED(status)) << jobs << " ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 130) << jobs << printed;
    ASSERT_TRUE(fs::exists(out / "sweep.csv")) << jobs << printed;
    int points = 0;
    for (const auto& point : fs::directory_iterator(out / "points")) {
      ++points;
      const auto record = nlohmann::json::parse(readFile(point.path() / "run.json"));
      EXPECT_EQ(record["status"], "interrupted") << jobs << " " << point.path();
      EXPECT_EQ(record["message"], "interrupted (SIGTERM); log.csv holds the steps done") << jobs;
    }
    EXPECT_EQ(points, jobs == "-j1" ? 1 : 2) << jobs;  // no point started after the stop
    EXPECT_NE(readFile(out / "sweep.md").find("Interrupted: " + std::to_string(points) + " of 3 points started"),
              std::string::npos)
        << jobs << readFile(out / "sweep.md");
  }
}

// The experiment axes before the robot ones, as --help says: a sweep file's
// vary, the command line's --vary, the file's vary_robot.
TEST_F(PabSweep, ExperimentAxesComeBeforeRobotAxesWhereverTheyAreGiven) {
  write("sw.yaml", "description: d\nexperiment: lip-case2\nvary_robot:\n  timing.swing: [0.3, 0.36]\n"
                   "vary:\n  noise.delta_max: [0]\n");
  const auto r = pab("sweep sw.yaml --vary 'noise.eta_max=[0, 0.01]' --set seeds=1 --set steps=5 --no-figures -q "
                     "--out sw");
  ASSERT_LE(r.code, 1) << r.err;
  const auto csv = readCsv(dir_ / "sw" / "sweep.csv");
  ASSERT_EQ(csv.size(), 5u) << r.err;
  EXPECT_EQ(std::vector<std::string>(csv[0].begin(), csv[0].begin() + 4),
            (std::vector<std::string>{"point", "noise.delta_max", "noise.eta_max", "robot:timing.swing"}));
  // The last axis, the robot's, varies fastest.
  EXPECT_EQ(csv[1][2] + " " + csv[1][3], "0 0.3");
  EXPECT_EQ(csv[2][2] + " " + csv[2][3], "0 0.36");
  EXPECT_EQ(csv[3][2] + " " + csv[3][3], "0.01 0.3");
}

// Backend lip runs a point's seeds in one process, so -j runs points side by
// side even when the experiment has several seeds: the same bytes as -j1.
TEST_F(PabSweep, LipPointsOfSeveralSeedsRunSideBySideWithJobs) {
  const std::string common = " --vary 'noise.eta_max=[0.01, 0.02]' --set seeds=1000 --set steps=1000 --set log.seeds=0 "
                             "--no-figures -q";
  ASSERT_LE(pab("sweep lip-case2" + common + " --out one -j1").code, 1);
  const auto r = pab("sweep lip-case2" + common + " --out two -j2");
  ASSERT_LE(r.code, 1) << r.err;
  EXPECT_EQ(readFile(dir_ / "one" / "sweep.csv"), readFile(dir_ / "two" / "sweep.csv"));
  for (const std::string point : {"01", "02"})
    EXPECT_EQ(readFile(dir_ / "one" / "points" / point / "summary.json"),
              readFile(dir_ / "two" / "points" / point / "summary.json"));
  // Side by side: the second point started before the first ended.
  const auto run = [&](const std::string& point) {
    return nlohmann::json::parse(readFile(dir_ / "two" / "points" / point / "run.json"));
  };
  EXPECT_LT(run("02")["start_utc"].get<std::string>(), run("01")["end_utc"].get<std::string>());
}

TEST_F(PabSweep, BadInputExitsTwoAndWritesNothing) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"lip-case2", "nothing to sweep"},
      {"lip-case2 --vary noise.eta=[1,2]", "--vary noise.eta=1: unknown key 'eta'"},
      {"lip-case2 --vary noise.eta_max=0.1", "must be a non-empty YAML list"},
      {"lip-case2 --vary noise.eta_max=[0.01,abc]", "--vary noise.eta_max=abc"},
      {"lip-case2 --vary noise.eta_max=1:2:1", "count from 2"},
      {"lip-case2 --vary noise.eta_max=[1] --vary noise.eta_max=[2]", "swept twice"},
      {"lip-case2 --vary-robot sim.mocap.noise=[0.01]", "--vary-robot sim.mocap.noise=0.01: unknown key 'noise'"},
      {"lip-case2 --vary-robot timing.swing=[0.3,-1]", "--vary-robot timing.swing=-1"},
      {"lip-case2 --vary noise.eta_max=[0.01] --metrics survival_rat", "did you mean 'survival_rate'"},
      {"case2 --vary sim.swing_adjustment=[true] --metrics landing", "unknown metric 'landing'"},
      {"mercury-hardware --vary hardware.port=[7700,7701]", "one experiment at a time"},
      {"nosuch --vary noise.eta_max=[0.01]", "nosuch"},
      {"nosuch", "no sweep or experiment named 'nosuch'"},
      // Backend lip reads a robot file only for the planner's defaults.
      {"lip-case2 --vary-robot sim.mocap.noise_sigma=[0.002,0.01]", "backend lip reads a robot file only"},
      {"lip-case2 --vary-robot timing.swing=[0.36] --vary-robot sim.mocap.noise_sigma=[0.002,0.01]",
       "no value of sim.mocap.noise_sigma changes them"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = pab("sweep " + args + " --out out -q");
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_TRUE(nothingWritten()) << args;
  }
}

}  // namespace
