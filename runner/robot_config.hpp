#pragma once
// A robot is data: robots/<name>/robot.yaml (this schema) plus its URDF, both
// embedded in the binary, or a robot.yaml on disk with its URDF beside it.
// Experiments take their planner parameters and timings from here unless they
// override them.

#include <map>
#include <string>
#include <vector>

#include "common/input_error.hpp"

#include "config/describe.hpp"
#include "planner/lip_planner.hpp"
#include "planner_schema.hpp"
#include "controller_schema.hpp"
#include "estimator_schema.hpp"
#include "sim_schema.hpp"

namespace pab::runner {

// Walking timings (facts file, "Timing and walking state machine").
struct RobotTiming {
  double control_rate = 1500.0;   // [Hz]
  double init_duration = 1.3;     // [s]
  double lift_duration = 2.0;     // [s]
  double release_time = 4.5;      // [s]
  double double_support = 0.01;   // [s]
  double transition = 0.03;       // [s]
  // [s] after touch-down. Facts: 0.03 (the release's script). The paper's
  // phase list (Sec. VI) has none: double support -> contact transition ->
  // swing -> double support, 0.37 s a step, its 2.7 steps/s.
  double touchdown_transition = 0.03;
  double swing = 0.33;            // [s]

  template <class V>
  void describe(V& v) {
    v.field("control_rate", control_rate, {.unit = "Hz", .doc = "controller and simulator rate", .min = 1.0, .max = 100000.0});
    v.field("init_duration", init_duration, {.unit = "s", .doc = "joint-position initialisation", .min = 0.0, .max = 60.0});
    // > 0: the lift-up ramps the foot force bounds over this time
    // (control::WalkingStateMachine refuses 0).
    v.field("lift_duration", lift_duration, {.unit = "s", .doc = "lift-up (contact transition) to body height", .min = 0.0, .max = 60.0, .min_exclusive = true});
    v.field("release_time", release_time, {.unit = "s", .doc = "base released from the virtual spring", .min = 0.0, .max = 600.0});
    v.field("double_support", double_support, {.unit = "s", .doc = "double-support phase of the walking loop", .min = 0.0, .max = 5.0});
    v.field("transition", transition, {.unit = "s", .doc = "contact transition before lift-off", .min = 0.0, .max = 5.0});
    v.field("touchdown_transition", touchdown_transition, {.unit = "s", .doc = "contact transition after touch-down (facts: 0.03; the paper's phase list: none)", .min = 0.0, .max = 5.0});
    v.field("swing", swing, {.unit = "s", .doc = "swing phase; the LIP step period", .min = 0.0, .max = 5.0, .min_exclusive = true});
  }
};

struct RobotConfig {
  std::string name;
  std::string urdf;  // relative to the robot.yaml
  std::vector<std::string> actuated_joints;
  std::vector<std::string> feet;  // foot frames, right then left
  planner::LipPlannerParams planner;
  RobotTiming timing;
  RobotController controller;
  RobotEstimator estimator;
  RobotSim sim;

  template <class V>
  void describe(V& v) {
    v.field("name", name, {.unit = "-", .doc = "robot name, as experiments refer to it; a file that extends a robot and sets none goes by its file's (robots/<dir>/robot.yaml: <dir>)", .required = true});
    v.field("urdf", urdf, {.unit = "-", .doc = "URDF file, relative to robot.yaml", .required = true});
    v.field("actuated_joints", actuated_joints, {.unit = "-", .doc = "actuated joint order of every joint vector", .required = true});
    v.field("feet", feet, {.unit = "-", .doc = "foot contact frames (right, left)", .required = true});
    v.field("planner", planner, {.doc = "LIP planner defaults"});
    v.field("timing", timing, {.doc = "walking state machine timings"});
    v.field("controller", controller, {.doc = "the walking controller (defaults: Mercury, control/walking_controller_params.cpp)"});
    v.field("estimator", estimator, {.doc = "state estimators (defaults: lib/estimation/estimator_params.hpp)"});
    v.field("sim", sim, {.doc = "the simulated robot and world (backend sim; defaults: Mercury, lib/sim/sim_params.hpp)"});
  }
};

struct LoadedRobot {
  RobotConfig config;
  std::string source;      // "robots/<name>/robot.yaml" (embedded path) or the file's path
  std::string label;       // the robot file in messages: "<embedded:robots/...>" or its path
  std::string urdf_path;   // embedded path or path on disk of the URDF
  std::string urdf_label;  // the URDF in messages
  std::string urdf_text;
  // Where each key of the robot file is: dotted paths as config::KeyOrigins
  // ("timing.swing"), list entries as "feet[1]". Keys the file leaves out are
  // absent.
  std::map<std::string, SourceLocation> origins;
  // The location of `key`, or the top of the robot file when it is not set there.
  SourceLocation where(const std::string& key) const;
};

std::vector<std::string> robotNames();  // embedded robots, sorted

// A robot given as a file rather than by name: has a '/' or ends in .yaml/.yml.
bool isRobotPath(const std::string& name_or_path);

// The name a robot file goes by when it extends a robot and sets no `name`:
// its directory's for a robot.yaml ("my-biped/robot.yaml": my-biped), else
// its stem ("stiff.yaml": stiff).
std::string robotFileName(const std::string& path);

// An embedded robot by name, or a robot file on disk (isRobotPath; its `urdf`
// is relative to it). Throws InputError at `where` for an unknown robot (with
// did-you-mean) or a missing file, and at the robot file's lines for a bad
// robot file. Checks, against the URDF (which must parse): `actuated_joints`
// lists every movable joint exactly once and nothing else, parents before
// children; `feet` are two distinct links; the timings fit the walking state
// machine (release after initialisation and lift-up).
LoadedRobot loadRobot(const std::string& name_or_path, const SourceLocation& where);

}  // namespace pab::runner
