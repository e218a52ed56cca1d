// `pab` on bad input and failed writes, as a user meets them: a clear
// message naming the file or flag, exit status 2 for bad input, and nothing
// left half-written.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "pab_fixture.hpp"

using namespace pab_test;

namespace {

class PabErrors : public PabCommand {
 protected:
  // `pab args` with files limited to `blocks` 512-byte blocks (ulimit -f in
  // sh): a write past it fails with EFBIG, as one on a full disk fails with
  // ENOSPC. SIGXFSZ ignored, so the write returns the error instead of killing pab.
  Result pabWithFileLimit(const std::string& args, int blocks) {
    const std::string cmd = "cd '" + dir_.string() + "' && trap '' XFSZ && ulimit -f " + std::to_string(blocks) +
                            " && '" PAB_BINARY "' " + args + " >../" + dir_.filename().string() +
                            ".out 2>../" + dir_.filename().string() + ".err";
    const int status = std::system(cmd.c_str());
    const fs::path out = dir_.parent_path() / (dir_.filename().string() + ".out");
    const fs::path err = dir_.parent_path() / (dir_.filename().string() + ".err");
    Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(out), readFile(err)};
    fs::remove(out);
    fs::remove(err);
    return r;
  }
};

// A second `extends` is bad input at its key, not a silent replacement.
TEST_F(PabErrors, SecondExtendsIsADuplicateKeyAtTheCommandLine) {
  write("two.yaml", "extends: lip-case2\ndescription: two\nextends: lip-case1\n");
  const auto r = pab("run two.yaml --no-figures -q --out out");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("two.yaml:3:1: duplicate key 'extends'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace

// A log that cannot be written whole (the disk full) fails the run at once:
// run.json says failed and why, no temporary is left, the exit status is 1
// and the message names the file and the cause.
TEST_F(PabErrors, FailedLogWriteMarksTheRunFailed) {
  const auto r = pabWithFileLimit("run lip-case2 --set steps=2000 --no-figures -q --out out", 64);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write out/log.csv: File too large"), std::string::npos) << r.err;
  const auto record = nlohmann::json::parse(readFile(dir_ / "out" / "run.json"));
  EXPECT_EQ(record["status"], "failed");
  EXPECT_EQ(record["exit_code"], 1);
  EXPECT_NE(record["message"].get<std::string>().find("File too large"), std::string::npos) << record;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
  for (const auto& entry : fs::directory_iterator(dir_ / "out"))
    EXPECT_FALSE(entry.path().filename().string().ends_with(".tmp")) << entry.path();
}

// A failure before the run started (its inputs could not be recorded)
// leaves no run directory at all.
TEST_F(PabErrors, FailedInputRecordLeavesNoRunDirectory) {
  const auto r = pabWithFileLimit("run lip-case2 --no-figures -q --out out", 4);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// A map that cannot be written whole leaves nothing (no partial file, no
// temporary), so the same command runs again once there is room.
TEST_F(PabErrors, TerrainWriteFailureLeavesNoPartialMap) {
  const auto failed = pabWithFileLimit("terrain mercury-rough --out map.bt", 1);
  EXPECT_EQ(failed.code, 1) << failed.err;
  EXPECT_NE(failed.err.find("cannot write terrain file 'map.bt'"), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("File too large"), std::string::npos) << failed.err;
  EXPECT_FALSE(fs::exists(dir_ / "map.bt"));
  for (const auto& entry : fs::directory_iterator(dir_)) ADD_FAILURE() << "left behind: " << entry.path();
  const auto retried = pab("terrain mercury-rough --out map.bt");
  EXPECT_EQ(retried.code, 0) << retried.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "map.bt"));
}

TEST_F(PabErrors, TerrainBadOutExitsTwoWithTheCause) {
  const struct {
    std::string out, cause;
  } cases[] = {{"nodir/t.bt", "directory 'nodir' does not exist"},
               {"''", "names no file"},
               {"maps/", "names no file"},
               {"/proc/x.bt", "cannot create a file in '/proc'"}};
  for (const auto& c : cases) {
    const auto r = pab("terrain mercury-rough --out " + c.out);
    EXPECT_EQ(r.code, 2) << c.out << ": " << r.err;
    EXPECT_NE(r.err.find(c.cause), std::string::npos) << c.out << ": " << r.err;
  }
  for (const auto& entry : fs::directory_iterator(dir_)) ADD_FAILURE() << "left behind: " << entry.path();
}

// urdfdom logs a mass it cannot read and drops the <inertial>: that is the
// file's error at its line, said once, not a robot without mass.
TEST_F(PabErrors, UrdfValueUrdfdomSkipsIsAnErrorAtItsLine) {
  std::string urdf = readFile(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf");
  const std::size_t at = urdf.find("mass value=\"8.0\"");
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, 16, "mass value=\"8.0x\"");
  const int line = 1 + static_cast<int>(std::count(urdf.begin(), urdf.begin() + static_cast<long>(at), '\n'));
  write("m2.urdf", urdf);
  const std::string expected = "pab: m2.urdf:" + std::to_string(line) + ": not a valid URDF: Inertial: mass [8.0x]";
  const auto model = pab("model m2.urdf");
  EXPECT_EQ(model.code, 2);
  EXPECT_EQ(model.err.find(expected), 0u) << model.err;
  std::string robot = readFile(PAB_SOURCE_DIR "/robots/mercury/robot.yaml");
  robot.replace(robot.find("mercury.urdf"), 12, "m2.urdf");
  write("robot.yaml", robot);
  write("e.yaml", "extends: case2\nrobot: robot.yaml\n");
  const auto run = pab("run e.yaml --set steps=30 --out out");
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(run.err.find(expected), 0u) << run.err;
  EXPECT_EQ(run.err.find("Error:"), std::string::npos) << "urdfdom's raw output: " << run.err;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
  EXPECT_TRUE(nothingWritten());
}

// A summary.json of the wrong shape is bad input at the file, not a raw
// JSON library error.
TEST_F(PabErrors, CompareOnAMisshapenSummaryNamesTheFile) {
  const struct {
    std::string summary, what;
  } cases[] = {{R"({"metrics": 5, "expectations": 3})", "\"metrics\" is not an object"},
               {R"({"metrics": {}, "expectations": 3})", "\"expectations\" is not a list"},
               {R"([1, 2])", "it is not a JSON object"},
               {R"({"expectations": [{"limit": "x"}]})", "expectations[0].limit is not a number or null"},
               {R"({"passed": "yes"})", "\"passed\" is not true or false"}};
  for (const auto& c : cases) {
    fs::create_directories(dir_ / "bad2");
    write("bad2/summary.json", c.summary);
    const auto r = pab("compare bad2 bad2 --no-figures --out c");
    EXPECT_EQ(r.code, 2) << c.summary << ": " << r.err;
    EXPECT_EQ(r.err, "pab: bad2/summary.json: not a run summary: " + c.what + "\n") << c.summary;
    EXPECT_FALSE(fs::exists(dir_ / "c"));
  }
}

// Backend sim never reads the LIP's sections (lip, noise) or the link's
// (hardware): a value there is an error at its key, as backend lip's is for sim.
TEST_F(PabErrors, SimBackendRefusesKeysItDoesNotRead) {
  for (const std::string key : {"noise.delta_max=0.1", "hardware.port=9", "lip.skip_steps=1"}) {
    const auto r = pab("run case2 --set steps=3 --set sim.skip_steps=0 --set " + key + " --out out");
    EXPECT_EQ(r.code, 2) << key << ": " << r.err;
    const std::string name = key.substr(0, key.find('='));
    EXPECT_NE(r.err.find("pab: --set " + key + ": backend sim does not read " + name), std::string::npos) << r.err;
    EXPECT_TRUE(nothingWritten()) << key;
  }
  write("noisy.yaml", "extends: case2\nnoise:\n  eta_max: 0.01\n");
  const auto r = pab("show noisy.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("noisy.yaml:3:"), std::string::npos) << r.err;
}

// lip.step_period is derived from the robot's swing and written out by `pab
// show` (and into run directories): such a file runs on a robot of another
// swing, and the value is not taken for one the user set.
TEST_F(PabErrors, ShownExperimentRunsOnARobotOfAnotherSwing) {
  write("case2.yaml", pab("show case2").out);
  write("slow.yaml", "extends: mercury\nname: slow\ntiming:\n  swing: 0.36\n");
  const auto r = pab("show case2.yaml --set robot=slow.yaml");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("step_period: 0.33"), std::string::npos) << r.out;  // the file's, unread by sim
}

// The defaults are no value given: every embedded experiment, and its fully
// resolved `pab show` output read back as a file, still loads.
TEST_F(PabErrors, EveryEmbeddedExperimentAndItsShownFileLoad) {
  std::istringstream list(pab("list").out);
  int shown = 0;
  bool in_experiments = false;
  for (std::string line; std::getline(list, line);) {
    if (line.starts_with("Experiments")) in_experiments = true;
    else if (!line.starts_with("  ")) in_experiments = false;
    else if (in_experiments) {
      const std::string name = line.substr(2, line.find(' ', 2) - 2);
      const auto show = pab("show " + name);
      ASSERT_EQ(show.code, 0) << name << ": " << show.err;
      write(name + ".yaml", show.out);
      const auto again = pab("show " + name + ".yaml");
      EXPECT_EQ(again.code, 0) << name << ": " << again.err;
      ++shown;
    }
  }
  EXPECT_GT(shown, 20);
}

// lip.skip_steps, as sim.skip_steps, must leave steps for the statistics an
// expectation checks.
TEST_F(PabErrors, LipSkipStepsMustLeaveStepsForTheStatistics) {
  const auto r = pab("run lip-case2 --set steps=2 --set lip.skip_steps=2 --out out");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "pab: --set lip.skip_steps=2: lip.skip_steps = 2 leaves none of the 2 steps for the statistics "
                   "expect.max_lateral_velocity checks: lip.skip_steps must be < steps\n");
  EXPECT_TRUE(nothingWritten());
  // One step left: accepted (its expect.min_steps of 100 then fails, exit 1).
  EXPECT_EQ(pab("run lip-case2 --set steps=3 --set lip.skip_steps=2 --no-figures -q --out out").code, 1);
}

// expect.min_X above expect.max_X: no run can meet both, so the experiment
// is refused at the key given last.
TEST_F(PabErrors, ContradictoryExpectationsAreRefused) {
  const auto r = pab("run lip-case2 --set expect.min_survival_rate=0.9 --set expect.max_survival_rate=0.1 --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pab: --set expect.min_survival_rate=0.9: expect.min_survival_rate = 0.9 is above "
                   "expect.max_survival_rate = 0.1 (--set expect.max_survival_rate=0.1): no run can meet both\n");
  EXPECT_TRUE(nothingWritten());
  write("ex.yaml", "extends: case2\nexpect:\n  min_median_landing_error: 0.5\n");
  const auto file = pab("show ex.yaml");
  EXPECT_EQ(file.code, 2);
  EXPECT_NE(file.err.find("pab: ex.yaml:3:"), std::string::npos) << file.err;
  EXPECT_NE(file.err.find("expect.max_median_landing_error = 0.015"), std::string::npos) << file.err;
  EXPECT_EQ(pab("show lip-case2 --set expect.min_survival_rate=0.5 --set expect.max_survival_rate=0.5").code, 0);
}

// A key both --set and swept: the axis would silently win, so it is refused
// at the set (the command line's or the sweep file's).
TEST_F(PabErrors, SweepRefusesAKeyBothSetAndSwept) {
  const auto r = pab("sweep lip-case2 --vary 'steps=[3,4]' --set steps=5 --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pab: --set steps=5: 'steps' is both set and swept (--vary): every point would take the swept "
                   "value; drop one of them\n");
  write("sw.yaml", "description: d\nexperiment: lip-case2\nvary:\n  steps: [3, 4]\nset:\n  steps: 5\n");
  const auto file = pab("sweep sw.yaml --out out");
  EXPECT_EQ(file.code, 2);
  EXPECT_NE(file.err.find("pab: sw.yaml:6:3: 'steps' is both set and swept (vary at sw.yaml:4)"), std::string::npos)
      << file.err;
  EXPECT_TRUE(nothingWritten());
}

// The layers merge, so a set mapping that names a swept key inside it (or a
// swept mapping that names a set key) would lose to the axis as silently as
// the same key would; one that names other keys is fine.
TEST_F(PabErrors, SweepRefusesASetMappingThatHoldsASweptKey) {
  const auto parent = pab("sweep lip-case2 --set 'noise={eta_max: 0.05}' --vary 'noise.eta_max=[0.01]' --out out");
  EXPECT_EQ(parent.code, 2);
  EXPECT_EQ(parent.err, "pab: --set noise={eta_max: 0.05}: 'noise.eta_max' is both set (in 'noise') and swept "
                        "(--vary): every point would take the swept value; drop one of them\n");
  const auto child = pab("sweep lip-case2 --set noise.eta_max=0.05 --vary 'noise=[{eta_max: 0.01}]' --out out");
  EXPECT_EQ(child.code, 2);
  EXPECT_EQ(child.err, "pab: --set noise.eta_max=0.05: 'noise.eta_max' is both set and swept (in 'noise') "
                       "(--vary): every point would take the swept value; drop one of them\n");
  write("sw.yaml", "description: d\nexperiment: lip-case2\nvary:\n  noise.eta_max: [0.01]\nset:\n"
                   "  noise: {eta_max: 0.05}\n");
  const auto file = pab("sweep sw.yaml --out out");
  EXPECT_EQ(file.code, 2);
  EXPECT_NE(file.err.find("pab: sw.yaml:6:3: 'noise.eta_max' is both set (in 'noise') and swept (vary at sw.yaml:4)"),
            std::string::npos)
      << file.err;
  EXPECT_TRUE(nothingWritten());
  // A set mapping of other keys, or a key that only starts alike, is no conflict.
  EXPECT_LE(pab("sweep lip-case2 --set 'noise={distribution: extreme}' --vary 'noise.eta_max=[0.01]' --set seeds=1 "
                "--set steps=3 -q --no-figures --out a")
                .code,
            1);
  EXPECT_LE(pab("sweep lip-case2 --set seeds=1 --vary 'seed=[1, 2]' --set steps=3 -q --no-figures --out b").code, 1);
}

// A metric named twice would be two equal columns: refused, at --metrics or
// at the sweep file's line.
TEST_F(PabErrors, SweepRefusesAMetricNamedTwice) {
  const auto r = pab("sweep lip-case2 --vary 'steps=[3,4]' --metrics survival_rate --metrics survival_rate --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pab: --metrics: metric 'survival_rate' is named twice\n");
  EXPECT_EQ(pab("sweep lip-case2 --vary 'steps=[3,4]' --metrics seeds_run,max_step,seeds_run --out out").code, 2);
  write("sw.yaml", "description: d\nexperiment: lip-case2\nvary:\n  steps: [3, 4]\n"
                   "metrics: [survival_rate, survival_rate]\n");
  const auto file = pab("sweep sw.yaml --out out");
  EXPECT_EQ(file.code, 2);
  EXPECT_EQ(file.err, "pab: sw.yaml:5:26: metric 'survival_rate' is named twice\n");
  EXPECT_TRUE(nothingWritten());
}

// `--vary KEY=` has no values: said so, not "got a mapping"; a range bound
// std::stod would half-read is refused, naming it.
TEST_F(PabErrors, SweepAxisValuesThatAreEmptyOrHalfNumbers) {
  const auto empty = pab("sweep lip-case2 --vary 'noise.eta_max=' --out out");
  EXPECT_EQ(empty.code, 2);
  EXPECT_EQ(empty.err, "pab: --vary noise.eta_max=: no values after 'noise.eta_max=': give a YAML list, e.g. "
                       "[0.01, 0.02], or start:stop:count\n");
  const auto bound = pab("sweep lip-case2 --vary noise.eta_max=0:1.2.3:3 --out out");
  EXPECT_EQ(bound.code, 2);
  EXPECT_EQ(bound.err, "pab: --vary noise.eta_max=0:1.2.3:3: start:stop:count: the stop '1.2.3' is not a number "
                       "(e.g. 0:0.06:5)\n");
  const auto exponent = pab("sweep lip-case2 --vary noise.eta_max=1e:2:2 --out out");
  EXPECT_EQ(exponent.code, 2);
  EXPECT_NE(exponent.err.find("the start '1e' is not a number"), std::string::npos) << exponent.err;
  write("sw.yaml", "description: d\nexperiment: lip-case2\nvary:\n  noise.eta_max:\n");
  const auto file = pab("sweep sw.yaml --out out");
  EXPECT_EQ(file.code, 2);
  EXPECT_EQ(file.err, "pab: sw.yaml:4:3: vary.noise.eta_max: the values must be a non-empty YAML list, e.g. "
                      "[0.01, 0.02], or start:stop:count; got no value (empty)\n");
  EXPECT_TRUE(nothingWritten());
}

// An error in what a sweep file gives names the file and the line it came
// from, not the command line.
TEST_F(PabErrors, SweepFileErrorsNameTheFileAndLine) {
  const struct {
    std::string body, error;
  } cases[] = {
      {"experiment: lip-case3\nvary:\n  steps: [3, 4]\n", "pab: s.yaml:2:13: experiment: unknown experiment 'lip-case3'"},
      {"experiment: nosuch.yaml\nvary:\n  steps: [3, 4]\n", "pab: s.yaml:2:13: experiment nosuch.yaml: no such experiment file"},
      {"experiment: lip-case2\nvary:\n  steps: [3, 4]\nmetrics: [survival_rate, nosuch]\n",
       "pab: s.yaml:5:26: unknown metric 'nosuch'"},
      {"experiment: lip-case2\nvary: {}\n", "pab: s.yaml:3:7: vary: names no key to sweep"},
      {"experiment: lip-case2\nset:\n  steps: 3\n", "pab: s.yaml: nothing to sweep: the sweep file has no vary:"},
  };
  for (const auto& c : cases) {
    write("s.yaml", "description: d\n" + c.body);
    const auto r = pab("sweep s.yaml --out out");
    EXPECT_EQ(r.code, 2) << c.body;
    EXPECT_EQ(r.err.find(c.error), 0u) << r.err;
    EXPECT_TRUE(nothingWritten());
  }
  // --metrics on the command line is the command line's.
  const auto r = pab("sweep s.yaml --vary 'seed=[1,2]' --metrics nosuch --out out");
  EXPECT_EQ(r.err.find("pab: --metrics: unknown metric 'nosuch'"), 0u) << r.err;
}

// A key given twice in a sweep file is refused at the second, at any level,
// before anything runs (yaml-cpp keeps both: one would silently win).
TEST_F(PabErrors, SweepFileDuplicateKeysAreRefusedAtTheirLine) {
  const struct {
    std::string body, error;
  } cases[] = {
      {"experiment: lip-case2\nvary:\n  steps: [3, 4]\nexperiment: lip-case1\n",
       "pab: s.yaml:5:1: duplicate key 'experiment' (first at line 2)\n"},
      {"experiment: lip-case2\nvary:\n  steps: [3, 4]\nset:\n  seeds: 2\nset:\n  seeds: 3\n",
       "pab: s.yaml:7:1: duplicate key 'set' (first at line 5)\n"},
      {"experiment: lip-case2\nvary:\n  noise.eta_max: [0.01]\n  noise.eta_max: [0.02]\n",
       "pab: s.yaml:5:3: duplicate key 'noise.eta_max' in 'vary' (first at line 4)\n"},
      {"experiment: lip-case2\nvary_robot:\n  timing.swing: [0.3]\n  timing.swing: [0.36]\n",
       "pab: s.yaml:5:3: duplicate key 'timing.swing' in 'vary_robot' (first at line 4)\n"},
      {"experiment: lip-case2\nvary:\n  noise.eta_max: [0.01]\nset: {steps: 4, steps: 6}\n",
       "pab: s.yaml:5:17: duplicate key 'steps' in 'set' (first at line 5)\n"},
      // One key in two spellings: a dotted key and a mapping that names it.
      {"experiment: lip-case2\nvary:\n  steps: [3, 4]\nset:\n  noise.eta_max: 0.01\n  noise: {eta_max: 0.02}\n",
       "pab: s.yaml:7:3: duplicate key 'noise.eta_max' in 'set' (here inside 'noise'; also at line 6)\n"},
      {"experiment: lip-case2\nvary:\n  steps: [3, 4]\nset:\n  noise: {eta_max: 0.02}\n  noise.eta_max: 0.01\n",
       "pab: s.yaml:7:3: duplicate key 'noise.eta_max' in 'set' (also at line 6, inside 'noise')\n"},
  };
  for (const auto& c : cases) {
    write("s.yaml", "description: d\n" + c.body);
    const auto r = pab("sweep s.yaml --out out -q");
    EXPECT_EQ(r.code, 2) << c.body;
    EXPECT_EQ(r.err, c.error) << c.body;
    EXPECT_TRUE(nothingWritten()) << c.body;
  }
  // A mapping and a dotted key below it that it does not name: both hold.
  write("s.yaml", "description: d\nexperiment: lip-case2\nvary:\n  steps: [3, 4]\nset:\n"
                  "  noise: {distribution: extreme}\n  noise.eta_max: 0.01\n  seeds: 1\n");
  EXPECT_LE(pab("sweep s.yaml --out out -q --no-figures").code, 1);
}

// An axis swept twice is named where it was given: the sweep file's line,
// or the command line's option.
TEST_F(PabErrors, SweptTwiceNamesWhereEachAxisCameFrom) {
  write("s.yaml", "description: d\nexperiment: lip-case2\nvary:\n  \"noise.eta_max,noise.delta_max\": [[0, 0]]\n"
                  "  noise.delta_max: [0.01]\n");
  const auto file = pab("sweep s.yaml --out out -q");
  EXPECT_EQ(file.code, 2);
  EXPECT_EQ(file.err, "pab: s.yaml:5:3: 'noise.delta_max' is swept twice (first by s.yaml:4:3)\n");
  write("t.yaml", "description: d\nexperiment: lip-case2\nvary:\n  noise.eta_max: [0.01]\n");
  const auto both = pab("sweep t.yaml --vary 'noise.eta_max=[0.02]' --out out -q");
  EXPECT_EQ(both.code, 2);
  EXPECT_EQ(both.err, "pab: --vary: 'noise.eta_max' is swept twice (first by t.yaml:4:3)\n");
  const auto line = pab("sweep lip-case2 --vary 'noise.eta_max=[1]' --vary 'noise.eta_max=[2]' --out out -q");
  EXPECT_EQ(line.code, 2);
  EXPECT_EQ(line.err, "pab: --vary: 'noise.eta_max' is swept twice (first by --vary)\n");
  EXPECT_TRUE(nothingWritten());
}

// log.csv's seed column holds the seed itself, above 2^53 too; a seed range
// that would pass 2^63 - 1 (the documented largest) is refused.
TEST_F(PabErrors, SeedsAreWrittenExactlyAndTheLastStaysInRange) {
  const auto r = pab("run lip-case2 --set seed=9007199254740993 --set seeds=2 --set log.seeds=2 --set steps=2 "
                     "--set lip.skip_steps=0 --no-figures -q --out big");
  ASSERT_LE(r.code, 1) << r.err;
  const auto rows = readCsv(dir_ / "big" / "log.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[1][0], "9007199254740993");
  EXPECT_EQ(rows[3][0], "9007199254740994");
  const auto past = pab("show lip-case2 --set seed=9223372036854775807 --set seeds=2");
  EXPECT_EQ(past.code, 2);
  EXPECT_NE(past.err.find("seed must be at most 9223372036854775806"), std::string::npos) << past.err;
  EXPECT_EQ(pab("show lip-case2 --set seed=9223372036854775806 --set seeds=2").code, 0);
}

// "--metrics ," names no metric: an error at --metrics, and the next flag is
// not taken for one.
TEST_F(PabErrors, EmptyMetricNameIsRefusedWithoutSwallowingTheNextFlag) {
  const auto r = pab("sweep lip-case2 --vary 'steps=[3,4]' --metrics , --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pab: --metrics: ',' has an empty metric name (give NAME,NAME,...)\n");
  EXPECT_EQ(pab("sweep lip-case2 --vary 'steps=[3,4]' --metrics survival_rate,,seeds_run --out out").code, 2);
  EXPECT_TRUE(nothingWritten());
  const auto two = pab("sweep lip-case2 --vary 'steps=[3,4]' --metrics survival_rate,seeds_run --metrics max_step "
                       "-q --no-figures --out out");
  EXPECT_NE(two.out.find("| survival_rate | seeds_run | max_step"), std::string::npos) << two.out << two.err;
}

// A bad --idle-timeout says what is wanted, not a range up to DBL_MAX.
TEST_F(PabErrors, BridgeIdleTimeoutErrorIsReadable) {
  for (const std::string value : {"0", "-1", "abc"}) {
    const auto r = pab("bridge --idle-timeout " + value);
    EXPECT_EQ(r.code, 2) << value;
    EXPECT_NE(r.err.find("--idle-timeout: '" + value + "' is not a number of seconds > 0"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("1.79769"), std::string::npos) << r.err;
  }
}

// An unknown option before any command is named as such; a file that is not
// YAML of keys is quoted in part, not printed whole.
TEST_F(PabErrors, UnknownTopLevelOptionIsNamedAndLongValuesAreCut) {
  const auto bogus = pab("--bogus");
  EXPECT_EQ(bogus.code, 2);
  EXPECT_EQ(bogus.err.find("pab: unknown option '--bogus'"), 0u) << bogus.err;
  EXPECT_EQ(pab("--version").code, 0);
  std::string text;
  for (int i = 0; i < 100; ++i) text += "line" + std::to_string(i) + ":x:0:0:a long line of a file that is not YAML\n";
  write("notes", text);  // a path, not .urdf: read as a robot file
  const auto model = pab("model ./notes");
  EXPECT_EQ(model.code, 2);
  EXPECT_LT(model.err.size(), 300u) << model.err;
  EXPECT_NE(model.err.find("...' (" + std::to_string(text.size() - 1) + " characters)"), std::string::npos)
      << model.err;
}
