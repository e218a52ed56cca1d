// `pab reproduce` end to end: every asserted claim of the paper holds, the
// report and figures are written, and the numbers agree with the committed
// reference (results/paper/summary.json) within the tolerances below, so a
// regression in any layer (dynamics, controller, estimator, planner) shows.
// One test: the reproduction runs once (about two minutes on two cores).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

Json readJson(const fs::path& p) {
  std::ifstream in(p);
  return Json::parse(in);
}

// Tolerance of a claim's value against the reference. The closed loop is
// deterministic for one binary, but another compiler or libm moves the
// trajectories (the walking is chaotic over tens of steps), so: verdicts
// exact, counts and fractions within one seed or a few steps, continuous
// errors within 50 % (or 2 mm / 0.05 m/s absolute, whichever is larger).
double tolerance(const std::string& key, double reference) {
  if (key.find("survival_rate") != std::string::npos) return 0.1;   // 2 of 20 seeds
  if (key.find("fall_step") != std::string::npos) return 3.0;       // steps
  if (key.find("min_steps") != std::string::npos) return 0.0;       // a run length: exact
  if (key.find("ball_inside") != std::string::npos) return 0.0;     // a verdict
  if (key.find("velocity") != std::string::npos || key.find("ydot") != std::string::npos)
    return std::max(0.5 * std::abs(reference), 0.05);
  return std::max(0.5 * std::abs(reference), 0.002);
}

TEST(PaperReproduction, ClaimsHoldAndMatchTheCommittedReference) {
  const fs::path dir = fs::temp_directory_path() / ("pab-paper-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cmd = "'" PAB_BINARY "' reproduce --quiet --out '" + dir.string() + "' > '" + dir.string() +
                          ".stdout' 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream out(dir.string() + ".stdout");
  const std::string printed{std::istreambuf_iterator<char>(out), std::istreambuf_iterator<char>()};
  ASSERT_TRUE(WIFEXITED(status)) << printed;
  EXPECT_EQ(WEXITSTATUS(status), 0) << printed;

  const Json fresh = readJson(dir / "summary.json");
  EXPECT_TRUE(fresh["passed"].get<bool>());
  for (const Json& c : fresh["claims"]) {
    if (c.contains("limit") || c.contains("band")) {  // asserted claims; "deviation" rows have neither
      EXPECT_EQ(c["verdict"], "pass") << c["claim"] << ": " << c["value"];
      // The verdict again, from the value and its bound, not from pab's grading.
      ASSERT_TRUE(c["value"].is_number()) << c["claim"] << ": an asserted claim without a value";
      const double v = c["value"].get<double>();
      if (c.contains("band")) {
        EXPECT_GE(v, c["band"][0].get<double>()) << c["claim"];
        EXPECT_LE(v, c["band"][1].get<double>()) << c["claim"];
      } else {
        const std::string relation = c["relation"].get<std::string>();
        const double limit = c["limit"].get<double>();
        ASSERT_TRUE(relation == "<=" || relation == ">=" || relation == "==") << relation;
        EXPECT_TRUE(relation == "<=" ? v <= limit : relation == ">=" ? v >= limit : v == limit)
            << c["claim"] << ": " << v << " " << relation << " " << limit;
      }
    }
  }

  for (const char* f : {"report.md", "figures/fig5b_uncertainty.png", "figures/fig6a_base_position.png",
                        "figures/fig7a_case1_phase.png", "figures/fig7b_case2_phase.png",
                        "figures/fig7c_estimation_error.png", "figures/fig7d_case2_position.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;

  // The report's split of case 2's landing errors: a row per bin, whose
  // steps are every one after case 2's 10 skipped (it balances its 100).
  {
    std::ifstream in(dir / "report.md");
    std::string line;
    bool in_section = false;
    int rows = 0, steps = 0;
    while (std::getline(in, line)) {
      if (line.rfind("## ", 0) == 0) in_section = line == "## Where case 2's landing errors come from";
      if (!in_section || line.rfind("| ", 0) != 0 || line.rfind("| planned", 0) == 0) continue;
      const std::size_t second = line.find(" | ") + 3;
      steps += std::stoi(line.substr(second, line.find(" | ", second) - second));
      ++rows;
    }
    EXPECT_EQ(rows, 5);  // the default bins of pab analyze landing
    EXPECT_EQ(steps, 90);
  }

  const fs::path reference_path = PAB_SOURCE_DIR "/results/paper/summary.json";
  ASSERT_TRUE(fs::exists(reference_path)) << "no committed reference; create it with pab reproduce --out results/paper";
  const Json reference = readJson(reference_path);
  ASSERT_EQ(fresh["claims"].size(), reference["claims"].size()) << "the set of claims changed: refresh the reference";
  for (std::size_t i = 0; i < fresh["claims"].size(); ++i) {
    const Json& f = fresh["claims"][i];
    const Json& r = reference["claims"][i];
    ASSERT_EQ(f["claim"], r["claim"]);
    const std::string key = f["run"].get<std::string>() + ":" + f["key"].get<std::string>();
    // The bounds are part of the claim: loosening one, or turning an asserted
    // claim into a reported deviation, must show here too.
    for (const char* field : {"run", "key", "paper", "relation", "limit", "band"})
      EXPECT_EQ(f.contains(field) ? f[field] : Json(), r.contains(field) ? r[field] : Json())
          << key << " (" << f["claim"] << "): " << field;
    EXPECT_EQ(f["verdict"] == "deviation", r["verdict"] == "deviation") << key << " (" << f["claim"] << ")";
    if (f["value"].is_null() || r["value"].is_null()) {  // no data (summary.json writes NaN as null)
      EXPECT_EQ(f["value"], r["value"]) << key << " (" << f["claim"] << ")";
      continue;
    }
    const double fv = f["value"].get<double>(), rv = r["value"].get<double>();
    EXPECT_NEAR(fv, rv, tolerance(key, rv)) << key << " (" << f["claim"] << ")";
  }
  fs::remove_all(dir);
  fs::remove(dir.string() + ".stdout");
}

}  // namespace
