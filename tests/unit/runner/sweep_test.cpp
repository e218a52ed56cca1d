// pab sweep's pieces: axis values, the grid, robot variant files, CSV fields.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>

#include "common/input_error.hpp"
#include "markdown_table.hpp"
#include "experiment_loader.hpp"
#include "sweep.hpp"
#include "sweep_file.hpp"
#include "sweep_tables.hpp"

namespace {

using namespace pab::runner;

TEST(SweepAxis, ListValuesKeepTheirYamlText) {
  const SweepAxis a = parseSweepAxes("planner.kappa=[[0.1, 0.1], [0.2,0.3]]", false, 0)[0];
  EXPECT_EQ(a.key, "planner.kappa");
  EXPECT_FALSE(a.robot);
  ASSERT_EQ(a.values.size(), 2u);
  // Each value parses back to the list it was.
  const YAML::Node second = YAML::Load(a.values[1]);
  ASSERT_TRUE(second.IsSequence());
  EXPECT_DOUBLE_EQ(second[0].as<double>(), 0.2);
  EXPECT_DOUBLE_EQ(second[1].as<double>(), 0.3);
  EXPECT_EQ(parseSweepAxes("robot=[mercury, mercury-leg-ik]", false, 0)[0].values,
            (std::vector<std::string>{"mercury", "mercury-leg-ik"}));
}

TEST(SweepAxis, RangeIsEvenlySpacedWithBothEndsExact) {
  const SweepAxis a = parseSweepAxes("noise.eta_max=0.1:0.3:5", true, 0)[0];
  EXPECT_TRUE(a.robot);
  EXPECT_EQ(a.label(), "robot:noise.eta_max");
  EXPECT_EQ(a.values, (std::vector<std::string>{"0.1", "0.15", "0.2", "0.25", "0.3"}));
  EXPECT_EQ(parseSweepAxes("x=2:-2:3", false, 0)[0].values, (std::vector<std::string>{"2", "0", "-2"}));
  EXPECT_EQ(parseSweepAxes("x=1e-3:3e-3:3", false, 0)[0].values, (std::vector<std::string>{"0.001", "0.002", "0.003"}));
}

TEST(SweepAxis, MalformedAxesAreInputErrorsNamingTheOption) {
  for (const char* bad : {"noeq", "=[1]", "k=0.1", "k=[]", "k=1:2:1", "k=1:2:x", "k={a: 1}", "k=[1", "a,=[1]",
                          "a,b=[1, 2]", "a,b=[[1, 2], [3]]", "a,b=0:1:3"}) {
    try {
      (void)parseSweepAxes(bad, false, 0);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const pab::InputError& e) {
      EXPECT_EQ(e.where().file.rfind("--vary ", 0), 0u) << bad << ": " << e.what();
    }
  }
  try {
    (void)parseSweepAxes("k=1", true, 0);
    ADD_FAILURE();
  } catch (const pab::InputError& e) {
    EXPECT_EQ(e.where().file.rfind("--vary-robot ", 0), 0u) << e.what();
  }
}

// The message for an axis that parses wrong, or "" if it parses.
std::string axisError(const std::string& assignment) {
  try {
    (void)parseSweepAxes(assignment, false, 0);
    return "";
  } catch (const pab::InputError& e) {
    return e.reason();
  }
}

// std::stod read "1.2.3" as 1.2 and "1e" as 1: a bound is a whole number or refused.
TEST(SweepAxis, RangeBoundsAreWholeNumbers) {
  EXPECT_EQ(axisError("noise.eta_max=0:1.2.3:3"), "start:stop:count: the stop '1.2.3' is not a number (e.g. 0:0.06:5)");
  EXPECT_EQ(axisError("noise.eta_max=1e:2:2"), "start:stop:count: the start '1e' is not a number (e.g. 0:0.06:5)");
  EXPECT_EQ(axisError("x=1e999:2:2"), "start:stop:count: the start '1e999' is not a number (e.g. 0:0.06:5)");
  for (const char* bad : {"x=--1:2:2", "x=1-:2:2", "x=.:2:2", "x=1:2e+:2", "x=+:1:2"})
    EXPECT_NE(axisError(bad).find("is not a number"), std::string::npos) << bad;
  EXPECT_EQ(parseSweepAxes("x=+1:-.5:2", false, 0)[0].values, (std::vector<std::string>{"1", "-0.5"}));
  EXPECT_EQ(parseSweepAxes("x= 1E-1 : 3e-1 :3", false, 0)[0].values, (std::vector<std::string>{"0.1", "0.2", "0.3"}));
}

// Nothing after '=' is an empty value, not "a mapping".
TEST(SweepAxis, AnEmptyValueIsSaidToBeEmpty) {
  for (const char* empty : {"noise.eta_max=", "noise.eta_max=  "})
    EXPECT_EQ(axisError(empty).find("no values after 'noise.eta_max='"), 0u) << empty << ": " << axisError(empty);
  EXPECT_NE(axisError("noise.eta_max=~").find("got no value (empty)"), std::string::npos) << axisError("k=~");
  EXPECT_NE(axisError("noise.eta_max={a: 1}").find("got a mapping"), std::string::npos);
}

TEST(SweepGrid, IsTheCartesianProductWithTheLastAxisFastest) {
  const std::vector<SweepAxis> axes{
      {"a", false, {"1", "2"}, 0, {}}, {"b", true, {"x", "y", "z"}, 1, {}}, {"c", false, {"0"}, 2, {}}};
  const auto grid = sweepGrid(axes);
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0], (std::vector<std::size_t>{0, 0, 0}));
  EXPECT_EQ(grid[1], (std::vector<std::size_t>{0, 1, 0}));
  EXPECT_EQ(grid[3], (std::vector<std::size_t>{1, 0, 0}));
  EXPECT_EQ(grid[5], (std::vector<std::size_t>{1, 2, 0}));
  std::set<std::vector<std::size_t>> distinct(grid.begin(), grid.end());
  EXPECT_EQ(distinct.size(), grid.size());
}

TEST(SweepGrid, KeysVariedTogetherShareOneDimension) {
  std::vector<SweepAxis> axes = parseSweepAxes("sim.mocap.noise_sigma,estimator.mocap.led_sigma=[[0.002, 0.002], "
                                               "[0.01, 0.01], [0.02, 0.005]]",
                                               true, 0);
  ASSERT_EQ(axes.size(), 2u);
  EXPECT_EQ(axes[0].key, "sim.mocap.noise_sigma");
  EXPECT_EQ(axes[1].key, "estimator.mocap.led_sigma");
  EXPECT_EQ(axes[1].values, (std::vector<std::string>{"0.002", "0.01", "0.005"}));
  axes.push_back(parseSweepAxes("steps=[10, 20]", false, 1)[0]);
  const auto grid = sweepGrid(axes);
  ASSERT_EQ(grid.size(), 6u);  // 3 x 2, not 3 x 3 x 2
  for (const auto& point : grid) EXPECT_EQ(point[0], point[1]);
  EXPECT_EQ(grid[1], (std::vector<std::size_t>{0, 0, 1}));
  EXPECT_EQ(grid[5], (std::vector<std::size_t>{2, 2, 1}));
}

TEST(RobotVariant, NestsTheKeysUnderOneMappingPerSection) {
  const std::string text =
      robotVariantYaml("/some dir/robot.yaml", {{"sim.mocap.noise_sigma", "0.01"},
                                                {"sim.mocap.latency", "0.008"},
                                                {"planner.kappa", "[0.2, 0.1]"},
                                                {"timing.swing", "0.3"}});
  const YAML::Node doc = YAML::Load(text);
  EXPECT_EQ(doc["extends"].as<std::string>(), "/some dir/robot.yaml");
  EXPECT_EQ(doc["name"].as<std::string>(),  // named for what it is, not after its base
            "some dir with sim.mocap.noise_sigma=0.01, sim.mocap.latency=0.008, planner.kappa=[0.2, 0.1], timing.swing=0.3");
  EXPECT_DOUBLE_EQ(doc["sim"]["mocap"]["noise_sigma"].as<double>(), 0.01);
  EXPECT_DOUBLE_EQ(doc["sim"]["mocap"]["latency"].as<double>(), 0.008);
  EXPECT_DOUBLE_EQ(doc["planner"]["kappa"][1].as<double>(), 0.1);
  EXPECT_DOUBLE_EQ(doc["timing"]["swing"].as<double>(), 0.3);
  EXPECT_EQ(doc.size(), 5u);  // extends, name, sim, planner, timing
  // One `sim:` and one `mocap:` (yaml-cpp would keep a duplicate key's first value silently).
  EXPECT_EQ(text.find("sim:"), text.rfind("sim:")) << text;
  EXPECT_EQ(text.find("mocap:"), text.rfind("mocap:")) << text;
}

TEST(SweepCsv, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csvField("0.01"), "0.01");
  EXPECT_EQ(csvField("[0.1, 0.2]"), "\"[0.1, 0.2]\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
}

// The reader undoes csvField's quoting (the fields written by hand, not by csvField).
TEST(SweepCsv, RecordsReadBackQuotedFields) {
  const auto rows = csvRecords("point,\"a,b\",status\n1,\"say \"\"hi\"\"\",\"two\nlines\"\n2,,x");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"point", "a,b", "status"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"1", "say \"hi\"", "two\nlines"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"2", "", "x"}));
}

TEST(MarkdownTable, PadsEveryColumnToItsWidestCell) {
  EXPECT_EQ(markdownTable({{"a", "bb"}, {"ccc", "d"}}), "| a   | bb |\n|-----|----|\n| ccc | d  |\n");
  EXPECT_EQ(metricText(0.123456789), "0.123457");
  EXPECT_EQ(metricText(std::nan("")), "no data");
}

TEST(MarkdownTable, ACellKeepsItsPipesAndLinesInsideIt) {
  EXPECT_EQ(markdownCell("|a - b| in x\nthen y"), "\\|a - b\\| in x then y");
  EXPECT_EQ(markdownCell("plain"), "plain");
}

TEST(NamedSweeps, AreEmbeddedUnderNamesNoExperimentHas) {
  const auto sweeps = embeddedSweeps();
  ASSERT_FALSE(sweeps.empty());
  for (const auto& sweep : sweeps) {
    for (const auto& experiment : embeddedExperiments())
      EXPECT_NE(sweep.name, experiment.name) << "pab sweep " << sweep.name << " would hide the experiment";
    const auto file = findSweepFile(sweep.name);
    ASSERT_TRUE(file.has_value());
    EXPECT_FALSE(file->options.axes.empty()) << sweep.name;
    EXPECT_NO_THROW((void)resolveExperiment(file->options.experiment, file->options.overrides)) << sweep.name;
  }
}

}  // namespace
