#pragma once
// Backend `lip`: the linear inverted pendulum stepped footstep by footstep with
// the velocity-reversal planner, as in the paper's analysis (Sec. IV, Eq. 19):
// at each foot switch the planner sees the CoM state plus an observation error
// delta, plans the landing location (Eq. 16, lib/planner), the foot lands off
// by eta, and the CoM swings over the new foot for one step period (closed
// form, lib/planner). x and y are independent pendulums with their own t' and
// kappa (Table I).
//
// A step is infeasible, and the robot falls, when the foot would land farther
// than `step_limit` from the CoM on either axis (|p + eta - x| > L: the leg's
// reach, paper Sec. IV-B assumption 1). The planner's own clipping to the
// stance-relative walking limits is not applied: at this level the question is
// whether the demanded step is reachable at all.

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "backend.hpp"
#include "backends/seeded_errors.hpp"
#include "experiment.hpp"
#include "planner/lip_planner.hpp"

namespace pab::runner {

struct LipSimulation {
  planner::LipPlannerParams planner;
  LipConfig lip;
  NoiseConfig noise;
  int steps = 0;
};

// One foot switch, as logged.
struct LipStepRecord {
  int index = 0;              // k
  double time = 0.0;          // [s] k T
  planner::LipState state;    // [m, m/s] CoM at the switch, world
  Eigen::Vector2d delta_position = Eigen::Vector2d::Zero();  // [m]   observation error (x, y)
  Eigen::Vector2d delta_velocity = Eigen::Vector2d::Zero();  // [m/s]
  Eigen::Vector2d eta = Eigen::Vector2d::Zero();             // [m]   landing error
  Eigen::Vector2d foot = Eigen::Vector2d::Zero();            // [m]   actual landing
  Eigen::Vector2d step = Eigen::Vector2d::Zero();            // [m]   foot - CoM
  bool fell = false;
};

struct LipSeedOutcome {
  int steps_completed = 0;
  int steps_counted = 0;  // completed switches from lip.skip_steps on: what the maxima are over
  bool survived = true;
  bool stopped = false;  // on_step asked to stop before the seed ended
  Eigen::Vector2d max_abs_position = Eigen::Vector2d::Zero();  // over counted switches, relative to target
  Eigen::Vector2d max_abs_velocity = Eigen::Vector2d::Zero();
  double max_step = 0.0;  // largest |step| over counted steps and both axes
};

// Runs one seed; `on_step(const LipStepRecord&) -> bool` sees every switch,
// including the one that fails, and returns false to stop early (Ctrl-C).
// No allocation.
template <class OnStep>
LipSeedOutcome simulateLipSeed(const LipSimulation& sim, std::uint64_t seed, OnStep&& on_step) {
  SeededErrors errors(seed, sim.noise);
  const double omega = sim.planner.omega();
  const Eigen::Vector2d& target = sim.planner.target;
  LipSeedOutcome outcome;
  LipStepRecord r;
  r.state.position = target + sim.lip.initial_position;
  r.state.velocity = sim.lip.initial_velocity;
  for (int k = 0; k < sim.steps; ++k) {
    r.index = k;
    r.time = k * sim.lip.step_period;
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector2d d = errors.delta();
      r.delta_position[axis] = d[0];
      r.delta_velocity[axis] = d[1];
      r.eta[axis] = errors.eta();
      const double planned = planner::velocityReversalLanding(
          r.state.position[axis] + d[0], r.state.velocity[axis] + d[1], omega,
          sim.planner.t_prime[axis], sim.planner.kappa[axis], target[axis]);
      r.foot[axis] = planned + r.eta[axis];
      r.step[axis] = r.foot[axis] - r.state.position[axis];
    }
    r.fell = r.step.cwiseAbs().maxCoeff() > sim.lip.step_limit;
    if (!on_step(static_cast<const LipStepRecord&>(r))) {
      outcome.stopped = true;
      break;
    }
    if (r.fell) {
      outcome.survived = false;
      break;
    }
    if (k >= sim.lip.skip_steps) {
      outcome.max_abs_position = outcome.max_abs_position.cwiseMax((r.state.position - target).cwiseAbs());
      outcome.max_abs_velocity = outcome.max_abs_velocity.cwiseMax(r.state.velocity.cwiseAbs());
      outcome.max_step = std::max(outcome.max_step, r.step.cwiseAbs().maxCoeff());
      ++outcome.steps_counted;
    }
    outcome.steps_completed = k + 1;
    r.state = planner::propagateLip(r.state, r.foot, omega, sim.lip.step_period);
  }
  return outcome;
}

LipSimulation lipSimulation(const Experiment& experiment);

// Backend `lip` checks the footstep-level claims only; a closed-loop
// expectation (falls, estimation and landing errors) is an InputError at its key.
void validateLipExperiment(const Experiment& experiment, const std::map<std::string, SourceLocation>& origins);

class LipBackend final : public StepBackend {
 public:
  explicit LipBackend(const Experiment& experiment);
  std::vector<LogColumn> columns() const override;
  Metrics run(LogSink& log, const RunControl& control) override;

 private:
  LipSimulation sim_;
  std::uint64_t first_seed_;
  int seeds_;
  int logged_seeds_;
  planner::UncertaintyParams analysis_;
  planner::ErrorBounds bounds_;
};

}  // namespace pab::runner
