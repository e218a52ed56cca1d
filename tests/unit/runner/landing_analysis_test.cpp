// pab analyze landing's split of the landing error, on tables written by hand:
// each step's command shortfall, tracking and swing time are known, and the
// log's own split (its y_error_ columns) signed outward with or without a trace.
#include "landing_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.hpp"

namespace {

using pab::runner::analyzeLandings;
using pab::runner::LandingAnalysisOptions;
using pab::runner::TraceTable;

TraceTable logTable() {
  TraceTable log;
  log.names = {"seed", "step", "t", "swing", "planned_y", "foot_y"};
  log.rows = {{1, 1, 1.0, 0, -0.10, -0.10},    // right foot lands at -0.10: the next stance foot
              {1, 2, 2.0, 1, 0.20, 0.17},      // left: a 0.30 m step outward (+y), lands 3 cm short
              {1, 3, 3.0, 0, -0.02, -0.03}};  // right: a 0.19 m step outward (-y), lands 1 cm past
  return log;
}

// Rows of the trace: single support (phase 5) over (1, 2] for step 2 and (2, 3]
// for step 3; the last such row is the touch-down.
TraceTable traceTable() {
  TraceTable t;
  t.names = {"seed", "t", "phase", "right_foot_y", "right_foot_z", "left_foot_y", "left_foot_z",
             "cmd_right_foot_y", "cmd_right_foot_z", "cmd_left_foot_y", "cmd_left_foot_z"};
  //         seed  t    ph  r_y    r_z   l_y    l_z   c_r_y  c_r_z  c_l_y  c_l_z
  t.rows = {{1, 1.5, 4, -0.10, 0.0, 0.0, 0.0, -0.10, 0.0, 0.0, 0.0},
            {1, 1.6, 5, -0.10, 0.0, 0.05, 0.05, -0.10, 0.0, 0.05, 0.05},
            {1, 1.9, 5, -0.10, 0.0, 0.16, 0.00, -0.10, 0.0, 0.18, 0.01},   // step 2's touch-down
            {1, 1.95, 6, -0.10, 0.0, 0.17, 0.0, -0.10, 0.0, 0.17, 0.0},
            {1, 2.2, 5, -0.05, 0.04, 0.17, 0.0, -0.05, 0.04, 0.17, 0.0},
            {1, 2.5, 5, -0.035, 0.0, 0.17, 0.0, -0.025, -0.002, 0.17, 0.0}};  // step 3's touch-down
  return t;
}

TEST(LandingAnalysis, SplitsEachLandingIntoCommandAndTracking) {
  LandingAnalysisOptions o;
  o.skip_steps = 0;
  o.edges = {0.25};
  const TraceTable trace = traceTable();
  const auto a = analyzeLandings(logTable(), &trace, o, "log.csv", "trace.csv");
  EXPECT_EQ(a.steps, 2);
  ASSERT_EQ(a.bins.size(), 2u);
  const auto& small = a.bins[0];  // step 3: stance -> target 0.19 m toward -y
  EXPECT_EQ(small.steps, 1);
  EXPECT_NEAR(small.swing_time, 0.3, 1e-12);
  EXPECT_NEAR(small.landed, 0.01, 1e-12);     // -0.03 vs -0.02, outward is -y
  EXPECT_NEAR(small.command, 0.005, 1e-12);   // -0.025 vs -0.02: 5 mm past
  EXPECT_NEAR(small.tracking, 0.01, 1e-12);   // -0.035 vs -0.025
  EXPECT_NEAR(small.command_height, -0.002, 1e-12);
  const auto& large = a.bins[1];  // step 2: 0.30 m toward +y
  EXPECT_EQ(large.steps, 1);
  EXPECT_NEAR(large.swing_time, 0.3, 1e-12);
  EXPECT_NEAR(large.landed, -0.03, 1e-12);
  EXPECT_NEAR(large.command, -0.02, 1e-12);
  EXPECT_NEAR(large.tracking, -0.02, 1e-12);
  EXPECT_NEAR(large.command_height, 0.01, 1e-12);
  EXPECT_EQ(large.low, 0.25);
  EXPECT_TRUE(std::isinf(large.high));
  EXPECT_TRUE(std::isnan(large.base_prediction));  // the log has no y_error_ columns
}

// The log's split: each part is planned - reached (y), reported + outward
// like `landed`, so a part that leaves the foot short of an outward target is
// negative. Step 2 steps toward +y, step 3 toward -y.
TraceTable logWithParts() {
  TraceTable log = logTable();
  for (const char* name : {"y_error_base_prediction", "y_error_tilt", "y_error_unfinished_swing", "y_error_joint_tracking",
                           "y_error_estimation"})
    log.names.emplace_back(name);
  const double nan = std::nan("");
  log.rows[0].insert(log.rows[0].end(), {nan, nan, nan, nan, nan});  // ended before the plan
  log.rows[1].insert(log.rows[1].end(), {0.012, 0.001, 0.010, 0.006, 0.001});    // 0.03 in all: 3 cm short
  log.rows[2].insert(log.rows[2].end(), {0.004, 0.0, -0.002, 0.007, 0.001});    // 0.01: 1 cm past
  return log;
}

TEST(LandingAnalysis, TheLogsSplitWithoutATrace) {
  LandingAnalysisOptions o;
  o.skip_steps = 0;
  o.edges = {0.25};
  const auto a = analyzeLandings(logWithParts(), nullptr, o, "log.csv", "trace.csv");
  EXPECT_EQ(a.steps, 2);
  const auto& small = a.bins[0];  // step 3, outward is -y: a part of +0.004 (planned - reached) is 4 mm past
  EXPECT_NEAR(small.landed, 0.01, 1e-12);
  EXPECT_NEAR(small.base_prediction, 0.004, 1e-12);
  EXPECT_NEAR(small.unfinished_swing, -0.002, 1e-12);
  EXPECT_NEAR(small.joint_tracking, 0.007, 1e-12);
  EXPECT_NEAR(small.estimation, 0.001, 1e-12);
  EXPECT_TRUE(std::isnan(small.swing_time));  // the trace's columns: no trace
  EXPECT_TRUE(std::isnan(small.command));
  const auto& large = a.bins[1];  // step 2, outward is +y: planned - reached = +0.012 is 12 mm short
  EXPECT_NEAR(large.landed, -0.03, 1e-12);
  EXPECT_NEAR(large.base_prediction, -0.012, 1e-12);
  EXPECT_NEAR(large.tilt, -0.001, 1e-12);
  EXPECT_NEAR(large.unfinished_swing, -0.010, 1e-12);
  EXPECT_NEAR(large.base_prediction + large.tilt + large.unfinished_swing + large.joint_tracking + large.estimation,
              large.landed, 1e-12);
  // With the trace too, both splits.
  const TraceTable trace = traceTable();
  const auto both = analyzeLandings(logWithParts(), &trace, o, "log.csv", "trace.csv");
  EXPECT_NEAR(both.bins[1].command, -0.02, 1e-12);
  EXPECT_NEAR(both.bins[1].base_prediction, -0.012, 1e-12);
  // Neither: nothing to analyse, said at the log.
  try {
    analyzeLandings(logTable(), nullptr, o, "log.csv", "trace.csv");
    FAIL() << "accepted";
  } catch (const pab::InputError& e) {
    EXPECT_EQ(e.where().file, "log.csv");
    EXPECT_NE(std::string(e.what()).find("y_error_"), std::string::npos) << e.what();
  }
}

TEST(LandingAnalysis, SkippedStepsAndEmptyBins) {
  LandingAnalysisOptions o;
  o.skip_steps = 2;  // step 3 only
  o.edges = {0.1, 0.25};
  const TraceTable trace = traceTable();
  const auto a = analyzeLandings(logTable(), &trace, o, "log.csv", "trace.csv");
  EXPECT_EQ(a.steps, 1);
  EXPECT_EQ(a.bins[0].steps, 0);
  EXPECT_TRUE(std::isnan(a.bins[0].landed));  // no data, not 0
  EXPECT_EQ(a.bins[1].steps, 1);
  EXPECT_EQ(a.bins[2].steps, 0);
}

TEST(LandingAnalysis, BadInputNamesTheFile) {
  LandingAnalysisOptions o;
  o.edges = {0.2, 0.1};
  const TraceTable trace = traceTable();
  try {  // the edges are the command line's, not the log's
    analyzeLandings(logTable(), &trace, o, "log.csv", "trace.csv");
    ADD_FAILURE() << "no error";
  } catch (const pab::InputError& e) {
    EXPECT_STREQ(e.what(), "--edges: bin edges must be finite and increasing, got 0.2,0.1");
  }
  o.edges = {0.1};
  o.skip_steps = 3;  // nothing left
  EXPECT_THROW(analyzeLandings(logTable(), &trace, o, "log.csv", "trace.csv"), pab::InputError);
  TraceTable no_commands = traceTable();
  no_commands.names[7] = "something_else";
  o.skip_steps = 0;
  try {
    analyzeLandings(logTable(), &no_commands, o, "log.csv", "trace.csv");
    FAIL() << "accepted";
  } catch (const pab::InputError& e) {
    EXPECT_EQ(e.where().file, "trace.csv");
    EXPECT_NE(std::string(e.what()).find("cmd_right_foot_y"), std::string::npos) << e.what();
  }
}

}  // namespace
