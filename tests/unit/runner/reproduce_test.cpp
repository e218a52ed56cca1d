// `pab reproduce`'s bookkeeping (runner/reproduce.hpp) with stand-in
// children: a script that copies each run from the committed reference
// (results/paper/runs) and, where a test says so, fails an expectation,
// crashes, sleeps until stopped or exits 130. Nothing here runs a simulation.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "reproduce.hpp"
#include "run_directory.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using pab::runner::ReproduceOptions;
using pab::runner::ReproduceResult;
using pab::runner::reproducePaper;
using pab::test::readFile;
using pab::test::TempDir;

Json readJson(const fs::path& p) { return Json::parse(readFile(p)); }
void writeJson(const fs::path& p, const Json& j) { std::ofstream(p) << j.dump(2); }

class Reproduce : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(fixture());
    fs::copy(fs::path(PAB_SOURCE_DIR) / "results" / "paper" / "runs", fixture() / "runs", fs::copy_options::recursive);
    fs::create_directories(fixture() / "behave");
    fs::create_directories(fixture() / "pids");
    // Job NAME: its pid in pids/NAME; behave/NAME.sleep: waits (up to 30 s)
    // for SIGINT, then exits 130; behave/NAME.nocopy: writes nothing;
    // behave/NAME.signal: kills itself with that signal; behave/NAME.code:
    // exits with that status (default 0).
    const std::string f = fixture().string();
    dir_.write("child.sh",
               "#!/bin/sh\n"
               "out=; prev=\n"
               "for a in \"$@\"; do [ \"$prev\" = --out ] && out=\"$a\"; prev=\"$a\"; done\n"
               "name=$(basename \"$out\")\n"
               "F='" + f + "'\n"
               "echo $$ > \"$F/pids/$name.tmp\" && mv \"$F/pids/$name.tmp\" \"$F/pids/$name\"\n"
               "if [ -f \"$F/behave/$name.sleep\" ]; then\n"
               "  trap 'exit 130' INT\n"
               "  i=0; while [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done\n"
               "fi\n"
               "[ -f \"$F/behave/$name.nocopy\" ] || cp -r \"$F/runs/$name\" \"$out\"\n"
               "[ -f \"$F/behave/$name.signal\" ] && kill -$(cat \"$F/behave/$name.signal\") $$\n"
               "[ -f \"$F/behave/$name.code\" ] && exit $(cat \"$F/behave/$name.code\")\n"
               "exit 0\n");
    fs::permissions(dir_.path() / "child.sh", fs::perms::owner_all);
  }
  fs::path fixture() const { return dir_.path() / "fixture"; }
  fs::path out() const { return dir_.path() / "out"; }
  void behave(const std::string& job, const std::string& what, const std::string& value = "") const {
    dir_.write("fixture/behave/" + job + "." + what, value);
  }
  ReproduceOptions options() const {
    ReproduceOptions o;
    o.out = out();
    o.root = dir_.path() / "results";
    o.jobs = 2;
    o.quiet = true;
    o.figures = false;
    o.self = (dir_.path() / "child.sh").string();
    o.command_line = "pab reproduce --test";
    return o;
  }
  // The message of the std::runtime_error reproducePaper throws.
  std::string errorOf(const ReproduceOptions& o) const {
    try {
      reproducePaper(o);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
  }
  // Whether the job's process is gone (exited and reaped, not orphaned).
  bool gone(const std::string& job) const {
    const fs::path p = fixture() / "pids" / job;
    if (!fs::exists(p)) return true;
    const pid_t pid = std::stoi(readFile(p));
    return ::kill(pid, 0) != 0 && errno == ESRCH;
  }
  TempDir dir_;
};

TEST_F(Reproduce, AsTheReferenceEveryRunsExpectationsCount) {
  const ReproduceResult r = reproducePaper(options());
  EXPECT_TRUE(r.passed);
  EXPECT_FALSE(r.interrupted);
  const Json summary = readJson(out() / "summary.json");
  EXPECT_EQ(summary["complete"], true);
  EXPECT_EQ(summary["claims"].size(), readJson(fs::path(PAB_SOURCE_DIR) / "results/paper/summary.json")["claims"].size());
  // mercury-oracle's three and lip-case2-run's four, beside the claims.
  ASSERT_EQ(summary["expectations"].size(), 7u);
  EXPECT_EQ(summary["expectations"][0]["run"], "mercury-oracle");
  EXPECT_EQ(summary["expectations"][0]["key"], "expect.min_steps");
  EXPECT_EQ(summary["expectations"][6]["run"], "lip-case2-run");
  const std::string report = readFile(out() / "report.md");
  EXPECT_NE(report.find("## The other runs' expectations"), std::string::npos);
  EXPECT_NE(report.find("| mercury-oracle | min_steps | 200 (>= 200) | pass |"), std::string::npos) << report;
  EXPECT_NE(report.find("| lip-case2-run | min_steps | 100 (>= 100) | pass |"), std::string::npos) << report;
  // Which binary wrote it, how and when: the report's own record.
  const Json& by = summary["provenance"];
  EXPECT_EQ(by["git"], pab::runner::buildInfo().git);
  EXPECT_EQ(by["pab_version"], pab::runner::buildInfo().version);
  EXPECT_EQ(by["command_line"], "pab reproduce --test");
  EXPECT_EQ(by["start_utc"].get<std::string>().size(), std::string("2026-12-12T07:47:00.123Z").size());
  EXPECT_NE(report.find("; pab " + pab::runner::buildInfo().version + ", git " + pab::runner::buildInfo().git + ", " +
                        pab::runner::buildInfo().build_type + ", started " + by["start_utc"].get<std::string>() + ")"),
            std::string::npos)
      << report.substr(0, 300);
}

// mercury-oracle's expectations are not claims of the paper, but a failed one
// fails the reproduction and is listed.
TEST_F(Reproduce, FailedExpectationOfAnyRunFailsTheReproduction) {
  const fs::path run = fixture() / "runs" / "mercury-oracle";
  Json s = readJson(run / "summary.json");
  s["expectations"][0]["passed"] = false;
  s["passed"] = false;
  writeJson(run / "summary.json", s);
  Json record = readJson(run / "run.json");
  record["status"] = "expectations_failed";
  record["exit_code"] = 1;
  writeJson(run / "run.json", record);
  behave("mercury-oracle", "code", "1");
  const ReproduceResult r = reproducePaper(options());
  EXPECT_FALSE(r.passed);
  const Json summary = readJson(out() / "summary.json");
  EXPECT_EQ(summary["passed"], false);
  EXPECT_EQ(summary["complete"], true);
  bool listed = false;
  for (const Json& e : summary["expectations"])
    listed = listed || (e["run"] == "mercury-oracle" && e["key"] == "expect.min_steps" && e["verdict"] == "fail");
  EXPECT_TRUE(listed) << summary["expectations"].dump();
  EXPECT_NE(readFile(out() / "report.md").find("| mercury-oracle | min_steps | 200 (>= 200) | FAIL |"), std::string::npos);
  EXPECT_NE(r.table.find("| mercury-oracle | min_steps | 200 (>= 200) | FAIL |"), std::string::npos);
}

// Exit 1 without a summary is a crash, not a failed expectation; the
// directory says it is not complete.
TEST_F(Reproduce, CrashedChildIsAnErrorNotAFailedExpectation) {
  behave("lip-case2-run", "nocopy");
  behave("lip-case2-run", "code", "1");
  const std::string e = errorOf(options());
  EXPECT_NE(e.find("lip-case2-run crashed or did not finish: exit status 1 without writing summary.json"),
            std::string::npos) << e;
  EXPECT_NE(e.find("lip-case2-run.log"), std::string::npos) << e;
  const Json summary = readJson(out() / "summary.json");
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["passed"], false);
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["unfinished"], Json::array());  // each exited; one broken
  EXPECT_EQ(summary["provenance"]["command_line"], "pab reproduce --test");
}

TEST_F(Reproduce, SummaryOfAnIncompleteRunIsAnError) {
  const fs::path run = fixture() / "runs" / "case2";
  Json s = readJson(run / "summary.json");
  s["complete"] = false;
  writeJson(run / "summary.json", s);
  const std::string e = errorOf(options());
  EXPECT_NE(e.find("case2 crashed or did not finish: exit status 0, its summary.json is not of a complete run"),
            std::string::npos) << e;
  // run.json's status must say the same as the exit status.
  s["complete"] = true;
  writeJson(run / "summary.json", s);
  Json record = readJson(run / "run.json");
  record["status"] = "failed";
  record["message"] = "the simulator diverged";
  writeJson(run / "run.json", record);
  fs::remove_all(out());
  const std::string failed = errorOf(options());
  EXPECT_NE(failed.find("case2 crashed or did not finish: exit status 0 but run.json: status failed, the simulator "
                        "diverged"),
            std::string::npos) << failed;
}

// The sufficiency sweep's points carry no expectations: one that did not
// complete (a crash, a stop) says nothing about Eq. 30, so the sweep is a
// broken run even when no certified point is among them.
TEST_F(Reproduce, SufficiencySweepWithAPointThatDidNotCompleteIsAnError) {
  const fs::path csv = fixture() / "runs" / "sufficiency" / "sweep.csv";
  std::string text = readFile(csv);
  const std::size_t row = text.find("\n20,");  // the last point: 0.03 / 0.06, not certified
  ASSERT_NE(row, std::string::npos);
  const std::size_t status = text.find(",completed,", row);
  ASSERT_NE(status, std::string::npos);
  text.replace(status, std::string(",completed,").size(), ",failed,");
  std::ofstream(csv) << text;
  behave("sufficiency", "code", "1");
  const std::string e = errorOf(options());
  EXPECT_NE(e.find("sufficiency crashed or did not finish: exit status 1, 1 of 20 points did not complete "
                   "(point 20: status failed)"),
            std::string::npos) << e;
  EXPECT_EQ(readJson(out() / "summary.json")["status"], "failed");
  // Every point completed but the sweep did not exit 0: not trusted either.
  std::ofstream(csv) << readFile(fs::path(PAB_SOURCE_DIR) / "results/paper/runs/sufficiency/sweep.csv");
  fs::remove_all(out());
  const std::string odd = errorOf(options());
  EXPECT_NE(odd.find("sufficiency crashed or did not finish: exit status 1 though every point completed"),
            std::string::npos) << odd;
}

// A child killed by a signal: the error says so, and the children still
// running are stopped and waited for before pab returns.
TEST_F(Reproduce, ChildKilledByASignalStopsAndWaitsForTheOthers) {
  behave("case2-seeds", "sleep");  // the first job: still running when the second dies
  behave("mercury-oracle", "signal", "KILL");
  const auto start = std::chrono::steady_clock::now();
  const std::string e = errorOf(options());
  EXPECT_NE(e.find("mercury-oracle crashed (killed by signal 9 (SIGKILL))"), std::string::npos) << e;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));  // not the sleeper's 30 s
  EXPECT_TRUE(gone("case2-seeds"));
  EXPECT_FALSE(fs::exists(fixture() / "pids" / "case1-seeds"));  // no job starts after a crash
  const Json summary = readJson(out() / "summary.json");
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_NE(readFile(out() / "report.md").find("not complete"), std::string::npos);
}

// A child that exits 130 (someone interrupted it) is an interrupted
// reproduction (exit 130), not an error.
TEST_F(Reproduce, ChildInterruptedIsAnInterruptedReproduction) {
  behave("case2-seeds", "code", "130");
  behave("mercury-oracle", "sleep");  // running beside it until stopped: nothing else ends first
  const ReproduceResult r = reproducePaper(options());
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.passed);
  const Json summary = readJson(out() / "summary.json");
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_EQ(summary["finished"], Json::array());
  EXPECT_TRUE(gone("mercury-oracle"));
  EXPECT_FALSE(fs::exists(fixture() / "pids" / "case1-seeds"));  // no job starts after it
}

// SIGINT or SIGTERM to pab: the running children are stopped and waited
// for, the directory marked, and reproducePaper returns interrupted.
void interruptTheParent(Reproduce& t, const fs::path& pids, const ReproduceOptions& o, int signal) {
  std::fflush(nullptr);
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    int code = 3;
    try {
      code = reproducePaper(o).interrupted ? 130 : 0;
    } catch (...) {
    }
    ::_exit(code);
  }
  for (int i = 0; i < 2400 && !(fs::exists(pids / "case2-seeds") && fs::exists(pids / "mercury-oracle")); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ::kill(parent, signal);
  int status = 0;
  ::waitpid(parent, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  (void)t;
}

TEST_F(Reproduce, InterruptStopsTheChildrenAndMarksTheDirectory) {
  behave("case2-seeds", "sleep");
  behave("mercury-oracle", "sleep");
  interruptTheParent(*this, fixture() / "pids", options(), SIGINT);
  EXPECT_TRUE(gone("case2-seeds"));
  EXPECT_TRUE(gone("mercury-oracle"));
  EXPECT_FALSE(fs::exists(fixture() / "pids" / "case1-seeds"));
  const Json summary = readJson(out() / "summary.json");
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_EQ(summary["finished"], Json::array());
  EXPECT_EQ(summary["unfinished"].size(), 14u);
  // Two ran at a time: the other twelve never started, and the report says so.
  EXPECT_EQ(summary["not_started"].size(), 12u);
  EXPECT_NE(readFile(out() / "report.md").find("Not started: "), std::string::npos);
  EXPECT_NE(readFile(out() / "report.md").find("not complete"), std::string::npos);
  // SIGTERM does the same.
  fs::remove_all(out());
  fs::remove_all(fixture() / "pids");
  fs::create_directories(fixture() / "pids");
  interruptTheParent(*this, fixture() / "pids", options(), SIGTERM);
  EXPECT_TRUE(gone("case2-seeds"));
  EXPECT_EQ(readJson(out() / "summary.json")["status"], "interrupted");
}

// A quoted axis value shifts no column; an empty survival rate is no data,
// not a throw, and a certified point without data does not pass.
TEST(ReproduceCsv, CertifiedFallsReadsQuotedAndEmptyCells) {
  TempDir dir;
  const auto csv = dir.write("sweep.csv",
                             "point,\"robot,variant\",status,directory,seeds_run,survival_rate,"
                             "analysis_ball_inside_feasible\n"
                             "1,\"a,b\",completed,points/01,100,1,1\n"
                             "2,\"c,d\",completed,points/02,100,0.5,0\n"
                             "3,\"e,f\",completed,points/03,10,0.9,1\n"
                             "4,\"g,h\",failed,points/04,0,,1\n");
  const pab::runner::SufficiencyCount c = pab::runner::certifiedFalls(csv);
  EXPECT_EQ(c.points, 4);
  EXPECT_EQ(c.certified_points, 3);
  EXPECT_EQ(c.no_data_points, 1);
  EXPECT_EQ(c.certified_seeds, 110);
  EXPECT_EQ(c.fallen_seeds, 1);
  EXPECT_EQ(c.unfinished, std::vector<std::string>{"point 4: status failed"});
}

}  // namespace
