// `pab analyze uncertainty` as a user runs it: the built binary, its exit
// codes, and its JSON checked against the library computed in this process.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/uncertainty.hpp"

namespace fs = std::filesystem;

namespace {

class AnalyzeCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pab-analyze-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Exit status of `pab analyze uncertainty ARGS`, run inside dir_.
  int run(const std::string& args) const {
    const std::string cmd = "cd '" + dir_.string() + "' && '" PAB_BINARY
                            "' analyze uncertainty " + args + " >stdout.txt 2>stderr.txt";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string read(const std::string& name) const {
    std::ifstream in(dir_ / name);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  fs::path dir_;
};

TEST_F(AnalyzeCommand, BadFlagsExitTwoAndWriteNothing) {
  const char* const bad[] = {
      "--delta -0.1",               // negative observation error
      "--eta -0.01,0.01",           // negative landing error
      "--delta 0.01 --eta 0.1,0.2", // one eta per delta
      "--t-prime 0",                // t' <= 0
      "--height -0.89",             // h <= 0
      "--step-period 0.40",         // > 2 t': unstable step map
      "--kappa -3",                 // unstable step map
      "--axis z",
      "--step-limit 0",
  };
  for (const char* args : bad) {
    EXPECT_EQ(run(std::string(args) + " --out out"), 2) << args;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << args;
    EXPECT_FALSE(fs::exists(dir_ / "results")) << args;
    const std::string err = read("stderr.txt");
    EXPECT_EQ(err.rfind("pab: ", 0), 0u) << args << ": " << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << args << ": " << err;
    EXPECT_TRUE(read("stdout.txt").empty()) << args;
  }
  EXPECT_NE(read("stderr.txt").find("--step-limit"), std::string::npos);
}

TEST_F(AnalyzeCommand, UnstableSetIsReportedAsUnstable) {
  EXPECT_EQ(run("--step-period 0.40"), 2);
  EXPECT_NE(read("stderr.txt").find("unstable"), std::string::npos) << read("stderr.txt");
}

TEST_F(AnalyzeCommand, NeverOverwritesAnExistingRunDirectory) {
  fs::create_directories(dir_ / "out");
  std::ofstream(dir_ / "out" / "keep.txt") << "mine";
  EXPECT_EQ(run("--no-figures --out out"), 2);
  EXPECT_EQ(read("out/keep.txt"), "mine");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "uncertainty.json"));
}

TEST_F(AnalyzeCommand, DefaultRunReproducesThePaperAndMatchesTheLibrary) {
  ASSERT_EQ(run(""), 0) << read("stderr.txt");
  // Default location: results/runs/uncertainty-<UTC>-s0/ under the current directory.
  fs::path run_dir;
  for (const auto& entry : fs::directory_iterator(dir_ / "results" / "runs")) run_dir = entry.path();
  ASSERT_FALSE(run_dir.empty());
  EXPECT_EQ(run_dir.filename().string().rfind("uncertainty-", 0), 0u);

  std::ifstream in(run_dir / "uncertainty.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["axis"], "y");

  const pab::planner::UncertaintyAnalysis an =
      pab::planner::analyzeUncertainty(pab::planner::UncertaintyParams{});
  ASSERT_EQ(j["settings"].size(), 2u);
  const pab::planner::ErrorBounds paper[] = {pab::planner::kPaperErrorsBefore,
                                             pab::planner::kPaperErrorsAfter};
  for (int i = 0; i < 2; ++i) {
    const pab::planner::BallBounds ball = pab::planner::ballBounds(an, paper[i]);
    EXPECT_DOUBLE_EQ(j["settings"][i]["delta_max"].get<double>(), paper[i].delta_max);
    EXPECT_NEAR(j["settings"][i]["radius"].get<double>(), ball.radius, 1e-12);
    EXPECT_NEAR(j["settings"][i]["c"].get<double>(), ball.c, 1e-12);
  }
  // The paper's result: the 0.03/0.045 ball is outside, the 0.002/0.015 ball inside.
  EXPECT_FALSE(j["settings"][0]["inside_feasible_set"].get<bool>());
  EXPECT_TRUE(j["settings"][1]["inside_feasible_set"].get<bool>());
  EXPECT_NEAR(std::abs(j["eigenvalues_A_c"][1]["re"].get<double>()), 0.812, 0.001);

  for (const char* f : {"run.json", "figures/fig5.gp", "figures/phase_flow.dat",
                        "figures/phase_switches.dat", "figures/feasible_region.dat",
                        "figures/balls.dat"})
    EXPECT_TRUE(fs::exists(run_dir / f)) << f;
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_GT(fs::file_size(run_dir / "figures/fig5a_phase.png"), 10000u);
    EXPECT_GT(fs::file_size(run_dir / "figures/fig5b_uncertainty.png"), 10000u);
  }
  // No temporary files left behind by the atomic writes.
  for (const auto& entry : fs::recursive_directory_iterator(run_dir))
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
}

// The error names the flag at fault: the one that cannot go with
// --experiment, or the partner a lone --delta or --eta needs (its default is
// the paper's pair, not one value per given setting).
TEST_F(AnalyzeCommand, FlagErrorsNameTheFlag) {
  EXPECT_EQ(run("--experiment lip-case1 --axis y --out out"), 2);
  EXPECT_EQ(read("stderr.txt"),
            "pab: --experiment: takes the planner and error bounds from the experiments; drop --axis\n");
  EXPECT_EQ(run("--delta 0.1 --out out"), 2);
  EXPECT_EQ(read("stderr.txt"), "pab: --eta: not given, but --delta is: give one --eta value per --delta value "
                                "(the default --eta 0.045,0.015 goes with the default --delta only)\n");
  EXPECT_EQ(run("--eta 0.1,0.2 --out out"), 2);
  EXPECT_EQ(read("stderr.txt").find("pab: --delta: not given, but --eta is"), 0u) << read("stderr.txt");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// An experiment file drives the analysis: its planner and error bounds, one
// setting per experiment, the same numbers as the flags that spell them out.
TEST_F(AnalyzeCommand, ExperimentsDriveTheAnalysisLikeTheEquivalentFlags) {
  ASSERT_EQ(run("--no-figures --experiment lip-case1 --experiment lip-case2 --out from_experiments"), 0)
      << read("stderr.txt");
  ASSERT_EQ(run("--no-figures --delta 0.03,0.002 --eta 0.045,0.015 --out from_flags"), 0)
      << read("stderr.txt");
  std::ifstream a(dir_ / "from_experiments" / "uncertainty.json");
  std::ifstream b(dir_ / "from_flags" / "uncertainty.json");
  const nlohmann::json ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  EXPECT_EQ(ja["settings"], jb["settings"]);
  EXPECT_FALSE(ja["settings"][0]["inside_feasible_set"].get<bool>());
  EXPECT_TRUE(ja["settings"][1]["inside_feasible_set"].get<bool>());

  // Mixing the two sources is ambiguous: refused, nothing written.
  EXPECT_EQ(run("--experiment lip-case1 --delta 0.01 --out mixed"), 2);
  EXPECT_EQ(run("--experiment no-such-experiment --out missing"), 2);
  EXPECT_FALSE(fs::exists(dir_ / "mixed"));
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

}  // namespace
