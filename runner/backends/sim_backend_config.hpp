#pragma once
// Experiment section `sim:` of backend `sim` (the closed loop on the ODE
// simulator, runner/backends/sim_backend.hpp). Light header: experiment.hpp
// includes it.

#include <array>
#include <span>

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

}  // namespace pab::runner
