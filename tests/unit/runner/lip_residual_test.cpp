// The LIP check of a trace (runner/lip_residual.hpp) on traces whose answer is
// known in closed form: an exact linear inverted pendulum, and one whose
// ground force passes a known distance beside the CoM.
#include "lip_residual.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/input_error.hpp"

namespace pab::runner {
namespace {

constexpr double kMass = 20.0, kGravity = 9.81, kHeight = 0.85;  // kg, m/s^2, m (CoM above the feet)
constexpr double kTick = 1.0 / 1500.0, kSwing = 0.3;              // s
constexpr int kSwingPhase = 5;

// Alternating swings of a LIP over feet at y = -+0.1, each starting 0.05 m
// beside the stance foot and moving away at 0.1 m/s. The ground force points
// at the CoM's ground projection shifted by `cmp_offset` toward the CoM
// (0: a LIP), so the CoM accelerates by g / h (d - cmp_offset).
TraceTable lipTrace(double cmp_offset) {
  TraceTable table;
  table.names = {"t", "phase", "com_y", "com_z", "com_vz", "right_foot_y", "left_foot_y", "right_foot_z",
                 "left_foot_z", "right_fy", "left_fy", "right_fz", "left_fz"};
  const double foot_z = 0.02, w2 = kGravity / kHeight;
  double t = 0.0;
  for (int swing = 0; swing < 4; ++swing) {
    const int stance = swing % 2;  // 0 right, 1 left
    const double foot = stance == 0 ? -0.1 : 0.1, side = stance == 0 ? 1.0 : -1.0;
    double d = 0.05 * side, v = 0.1 * side;  // CoM relative to the stance foot, toward the other foot
    for (int k = 0; k < 30; ++k, t += kTick)  // double support before each swing
      table.rows.push_back({t, 3, 0, foot_z + kHeight, 0, -0.1, 0.1, foot_z, foot_z, 0, 0, kMass * kGravity / 2,
                            kMass * kGravity / 2});
    for (int k = 0; k * kTick < kSwing; ++k, t += kTick) {
      const double pull = d - (d > 0 ? cmp_offset : -cmp_offset);
      const double fy = kMass * w2 * pull, fz = kMass * kGravity;
      std::vector<double> row = {t, kSwingPhase, foot + d, foot_z + kHeight, 0.0, -0.1, 0.1, foot_z, foot_z,
                                 stance == 0 ? fy : 0.0, stance == 1 ? fy : 0.0, stance == 0 ? fz : 0.0,
                                 stance == 1 ? fz : 0.0};
      table.rows.push_back(row);
      v += w2 * pull * kTick;
      d += v * kTick;
    }
  }
  return table;
}

LipResidualOptions options() {
  LipResidualOptions o;
  o.gravity = kGravity;
  o.height = kHeight;
  o.swing_phase = kSwingPhase;
  return o;
}

TEST(LipResidual, AnExactPendulumHasTheLipStiffnessAndItsPivotAtTheFoot) {
  const LipResidual r = lipResidual(lipTrace(0.0), options(), "synthetic");
  EXPECT_NEAR(r.mass, kMass, 1e-9);
  EXPECT_EQ(r.swings, 4);
  EXPECT_NEAR(r.lip_stiffness, kGravity / kHeight, 1e-12);
  EXPECT_NEAR(r.fitted_stiffness, kGravity / kHeight, 1e-9);
  ASSERT_EQ(r.bins.size(), 10u);  // 0.3 s in 0.03 s bins
  for (const LipResidualBin& b : r.bins) {
    EXPECT_NEAR(b.stiffness, kGravity / kHeight, 1e-9) << b.start;
    EXPECT_NEAR(b.intercept, 0.0, 1e-12) << b.start;
    EXPECT_NEAR(b.normal_force, kMass * kGravity, 1e-9) << b.start;
    EXPECT_GT(b.offset, 0.05);  // the CoM moves away from the stance foot
  }
}

TEST(LipResidual, AForceBesideTheCoMShowsAsTheCmpOffset) {
  const double offset = 0.02;  // m toward the CoM
  const LipResidual r = lipResidual(lipTrace(offset), options(), "synthetic");
  for (const LipResidualBin& b : r.bins) {
    EXPECT_NEAR(b.intercept, offset, 1e-12) << b.start;
    // F / (M d) = g / h (1 - offset / d), below the LIP's g / h.
    EXPECT_LT(b.stiffness, kGravity / kHeight * (1.0 - offset / (b.offset + 0.02))) << b.start;
    EXPECT_GT(b.stiffness, 0.0) << b.start;
  }
}

TEST(LipResidual, ASwingUnderWayWhenTheTraceStartsIsSkipped) {
  TraceTable table = lipTrace(0.0);
  table.rows.erase(table.rows.begin(), table.rows.begin() + 100);  // from inside the first swing
  const LipResidual r = lipResidual(table, options(), "synthetic");
  EXPECT_EQ(r.swings, 3);
  EXPECT_EQ(r.samples, 3 * static_cast<int>(std::ceil(kSwing / kTick - 1e-9)));
}

TEST(LipResidual, ATraceWithoutTheDynamicsColumnsIsRefusedByName) {
  TraceTable table = lipTrace(0.0);
  std::replace(table.names.begin(), table.names.end(), std::string("com_y"), std::string("y"));  // a plain trace: base y
  try {
    lipResidual(table, options(), "run/trace.csv");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run/trace.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("com_y"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("log.trace_dynamics"), std::string::npos) << e.what();
  }
}

TEST(LipResidual, ReadsTheCsvAndNamesTheLineOfABadCell) {
  const auto path = std::filesystem::temp_directory_path() / "pab_lip_residual_test.csv";
  std::ofstream(path) << "t [s],phase,com_y [m]\n0,5,0.1\n0.001,5,oops\n";
  try {
    readTraceCsv(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 3);
    EXPECT_NE(e.reason().find("oops"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "t [s],phase,com_y [m]\n0,5,0.1\n";
  const TraceTable table = readTraceCsv(path);
  EXPECT_EQ(table.names, (std::vector<std::string>{"t", "phase", "com_y"}));
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_DOUBLE_EQ(table.rows[0][2], 0.1);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pab::runner
