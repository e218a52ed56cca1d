// pab sweep's figures: each curve joins its points in x order, whatever
// order --vary gave the values in, and the x axis carries the key's unit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "sweep_figures.hpp"

namespace pab::runner {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SweepFigures, CurvesJoinTheirPointsInXOrder) {
  // --vary 'steps=[30,10,20]' --vary 'seed=[1,2]': grid order 30/1, 30/2, 10/1, ...
  const std::vector<SweepAxis> axes{{"steps", false, {"30", "10", "20"}, 0, {}},
                                    {"seed", false, {"1", "2"}, 1, {}}};
  std::vector<SweepPoint> points;
  for (const char* steps : {"30", "10", "20"})
    for (const char* seed : {"1", "2"}) {
      SweepPoint p;
      p.number = points.size() + 1;
      p.values = {steps, seed};
      p.run.metrics.set("max_abs_ydot", std::stod(steps) + std::stod(seed) / 4.0);
      points.push_back(std::move(p));
    }
  const fs::path dir = fs::temp_directory_path() / ("pab-sweep-figures-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  EXPECT_TRUE(drawSweepFigures(dir, axes, points, {"max_abs_ydot"}).empty());
  EXPECT_EQ(readText(dir / "figures" / "max_abs_ydot.dat"),
            "# steps max_abs_ydot, one block per curve\n"
            "10 10.25\n20 20.25\n30 30.25\n\n\n"
            "10 10.5\n20 20.5\n30 30.5\n\n\n");
  fs::remove_all(dir);
}

TEST(SweepFigures, AxisLabelsCarryTheKeysUnit) {
  EXPECT_EQ(axisLabelWithUnit({"noise.eta_max", false, {}, 0, {}}), "noise.eta_max [m]");
  EXPECT_EQ(axisLabelWithUnit({"timing.control_rate", true, {}, 0, {}}), "robot:timing.control_rate [Hz]");
  EXPECT_EQ(axisLabelWithUnit({"steps", false, {}, 0, {}}), "steps");  // a count: no unit
  EXPECT_EQ(axisLabelWithUnit({"no.such.key", false, {}, 0, {}}), "no.such.key");
}

}  // namespace
}  // namespace pab::runner
