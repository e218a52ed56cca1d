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

}  // namespace
}  // namespace pab::runner
