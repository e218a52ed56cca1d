// The run figures plot the lateral state by the log's column names: the
// backends lay their log.csv out differently, and the sim log's 6th and 7th
// columns (which the figures once used for every backend) are planned_y and
// foot_x, not y and ydot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "backends/lip_backend.hpp"
#include "backends/sim_backend.hpp"
#include "experiment_loader.hpp"
#include "figures.hpp"

namespace pab::runner {
namespace {

namespace fs = std::filesystem;

// A log.csv holding only the header `columns` give, as run_experiment writes it.
fs::path headerOnlyLog(const std::vector<LogColumn>& columns, const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("pab-figures-" + name + ".csv");
  std::ofstream out(path);
  for (std::size_t i = 0; i < columns.size(); ++i)
    out << (i ? "," : "") << columns[i].name << (columns[i].unit.empty() ? "" : " [" + columns[i].unit + "]");
  out << "\n";
  return path;
}

std::string nameAt(const std::vector<LogColumn>& columns, const std::string& one_based) {
  return columns[static_cast<std::size_t>(std::stoi(one_based) - 1)].name;
}

TEST(RunFigures, PlotTheLateralStateOfEachBackendsLog) {
  const LipBackend lip(resolveExperiment("lip-case2").config);
  const SimStepBackend sim(resolveExperiment("case2").config);
  for (const auto& [name, columns, time, y, ydot] :
       {std::tuple{"lip", lip.columns(), "time", "y", "ydot"}, std::tuple{"sim", sim.columns(), "t", "com_y", "com_vy"}}) {
    const fs::path log = headerOnlyLog(columns, name);
    const auto c = lateralColumns(log);
    ASSERT_TRUE(c.has_value()) << name;
    EXPECT_EQ(nameAt(columns, c->time), time) << name;
    EXPECT_EQ(nameAt(columns, c->y), y) << name;
    EXPECT_EQ(nameAt(columns, c->ydot), ydot) << name;
    fs::remove(log);
  }
  // Several seeds in one log: the figures draw the first row's seed.
  const SimStepBackend sim_columns(resolveExperiment("case2").config);
  const fs::path seeds = headerOnlyLog(sim_columns.columns(), "seeds");
  std::ofstream(seeds, std::ios::app) << "7,1,4.8\n8,1,4.8\n";
  const auto multi = lateralColumns(seeds);
  ASSERT_TRUE(multi.has_value());
  EXPECT_EQ(nameAt(sim_columns.columns(), multi->seed), "seed");
  EXPECT_EQ(multi->first_seed, "7");
  EXPECT_EQ(multi->y_name, "com_y");
  fs::remove(seeds);
  EXPECT_FALSE(lateralColumns(fs::temp_directory_path() / "pab-figures-no-such.csv").has_value());
  const fs::path other = headerOnlyLog({{"seed", "", ""}, {"step", "", ""}}, "other");
  EXPECT_FALSE(lateralColumns(other).has_value());
  fs::remove(other);
}

// 1-based number of column `name`, as gnuplot's "using" counts.
std::string numberOf(const std::vector<LogColumn>& columns, const std::string& name) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name) return std::to_string(i + 1);
  ADD_FAILURE() << "no column " << name;
  return "?";
}

// backend hardware's log.csv layout (runner/backends/hardware_backend.cpp;
// its backend connects when built, so it is written out here): the robot's
// estimate of the base in com_y and com_vy.
const std::vector<LogColumn> kHardwareColumns{
    {"step", "", ""}, {"t", "s", ""}, {"swing", "", ""}, {"planned_x", "m", ""}, {"planned_y", "m", ""},
    {"foot_x", "m", ""}, {"foot_y", "m", ""}, {"landing_error_estimated", "m", ""}, {"com_x", "m", ""},
    {"com_y", "m", ""}, {"com_vx", "m/s", ""}, {"com_vy", "m/s", ""}, {"predicted_vy", "m/s", ""}};

// The script plots y against ydot and y against time from the columns of
// those names (swapping y and ydot, or plotting planned_y, fails here), and
// says which base it is.
TEST(RunFigures, ScriptPlotsTheLateralStateColumnsOfEachBackend) {
  const LipBackend lip(resolveExperiment("lip-case2").config);
  const SimStepBackend sim(resolveExperiment("case2").config);
  struct Case {
    const char* name;
    std::vector<LogColumn> columns;
    const char *time, *y, *ydot;
    bool estimated;
    const char* what;
  };
  for (const Case& k : {Case{"lip", lip.columns(), "time", "y", "ydot", false, "CoM"},
                        Case{"sim", sim.columns(), "t", "com_y", "com_vy", false, "base"},
                        Case{"hardware", kHardwareColumns, "t", "com_y", "com_vy", true, "base (estimated)"}}) {
    const fs::path log = headerOnlyLog(k.columns, k.name);
    const auto c = lateralColumns(log);
    ASSERT_TRUE(c.has_value()) << k.name;
    const fs::path dir = log.parent_path();
    const std::string script = runFiguresScript(dir, *c, "", k.estimated);
    // Appended, not "'" + string&&: GCC 12's -Wstringop-overflow misfires on that.
    std::string data = "'";
    data += (dir / "log.csv").string();
    data += "' every ::1 using ";
    const std::string y = numberOf(k.columns, k.y), ydot = numberOf(k.columns, k.ydot), t = numberOf(k.columns, k.time);
    EXPECT_NE(script.find(data + y + ":" + ydot + " with linespoints"), std::string::npos) << k.name << "\n" << script;
    // The position plot draws points too: one row is one mark, not an empty plot.
    EXPECT_NE(script.find(data + t + ":" + y + " with linespoints pt 7"), std::string::npos) << k.name << "\n" << script;
    EXPECT_EQ(script.find("with lines "), std::string::npos) << k.name;
    EXPECT_NE(script.find("'lateral phase of the " + std::string(k.what) + " at the foot switches'"), std::string::npos)
        << k.name << "\n" << script;
    EXPECT_NE(script.find("'lateral " + std::string(k.what) + " position at the foot switches'"), std::string::npos)
        << k.name << "\n" << script;
    fs::remove(log);
  }
  // The hardware columns by number, should the layout above drift from the backend's.
  const fs::path hw = headerOnlyLog(kHardwareColumns, "hardware-numbers");
  const std::string script = runFiguresScript(hw.parent_path(), *lateralColumns(hw), "", true);
  EXPECT_NE(script.find(" using 10:12 with linespoints"), std::string::npos) << script;
  EXPECT_NE(script.find(" using 2:10 with linespoints"), std::string::npos) << script;
  fs::remove(hw);
}

}  // namespace
}  // namespace pab::runner
