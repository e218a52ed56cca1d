#pragma once
// Experiment section `sim:` of backend `sim` (the closed loop on the ODE
// simulator, runner/backends/sim_backend.hpp). Light header: experiment.hpp
// includes it.

#include <array>
#include <map>
#include <span>
#include <string>

#include "common/input_error.hpp"
#include "config/describe.hpp"

namespace pab::runner {

// Which estimator feeds the planner and the controller (paper Sec. V).
enum class SimEstimator { kinematics, mocap, oracle };
constexpr std::array<config::EnumEntry<SimEstimator>, 3> kSimEstimators{{
    {SimEstimator::kinematics, "kinematics"}, {SimEstimator::mocap, "mocap"}, {SimEstimator::oracle, "oracle"}}};
constexpr std::span<const config::EnumEntry<SimEstimator>> enumEntries(SimEstimator) { return kSimEstimators; }

struct SimRunConfig {
  SimEstimator estimator = SimEstimator::mocap;  // the paper's case 2
  bool swing_adjustment = true;                  // paper Eq. 31 (case 2 on, case 1 off)
  int skip_steps = 10;  // steps left out of the velocity and landing statistics (start transient)

  template <class V>
  void describe(V& v) {
    v.field("estimator", estimator, {.unit = "-", .doc = "state estimator: kinematics (case 1), mocap (case 2), oracle (ground truth, tests only)"});
    v.field("swing_adjustment", swing_adjustment, {.unit = "-", .doc = "swing-leg trajectory adjustment of paper Eq. 31"});
    v.field("skip_steps", skip_steps, {.unit = "", .doc = "first steps left out of the landing and velocity statistics", .min = 0.0, .max = 1e6});
  }
};

struct Experiment;
struct LoadedRobot;

// Everything backend `sim` needs of an experiment and its robot, checked when
// the experiment is resolved, before a run directory exists: the robot file's
// controller legs drive its actuated joints and stand on its feet, per-joint
// vectors fit; its sim section and timing.control_rate (the simulator's rate)
// pass sim::SimParams::validate; the feet have <collision> boxes; every URDF name the
// simulator and the estimator use (IMU, LEDs, ankles, model mismatch) exists;
// sim.skip_steps leaves steps for the statistics an expectation checks.
// Throws InputError at the robot or experiment key at fault (`origins`: the
// experiment's key locations), or at the URDF for names it lacks.
// Defined in sim_backend_validation.cpp.
void validateSimExperiment(const LoadedRobot& robot, const Experiment& experiment,
                           const std::map<std::string, SourceLocation>& origins);

}  // namespace pab::runner
