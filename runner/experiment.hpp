#pragma once
// An experiment: one typed section per component, defaults in code and in the
// robot file, overridden by the experiment file (and its `extends` parents)
// and by --set. The field lists below are the schema: they drive loading,
// `pab show`, --set validation and the table in experiments/README.md.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "backends/hardware_config.hpp"
#include "backends/sim_backend_config.hpp"
#include "config/describe.hpp"
#include "planner/lip_planner.hpp"
#include "planner/uncertainty.hpp"
#include "planner_schema.hpp"

namespace pab::runner {

struct Metrics;  // backend.hpp

// How the bounded observation and landing errors are drawn each step.
enum class ErrorDistribution {
  uniform,  // uniform in the ball |delta| <= delta_max and in [-eta_max, eta_max]
  extreme,  // on the bound: |delta| = delta_max in a random direction, eta = +-eta_max
};
constexpr std::array<config::EnumEntry<ErrorDistribution>, 2> kErrorDistributions{{
    {ErrorDistribution::uniform, "uniform"}, {ErrorDistribution::extreme, "extreme"}}};
constexpr std::span<const config::EnumEntry<ErrorDistribution>> enumEntries(ErrorDistribution) {
  return kErrorDistributions;
}

// Paper Eq. 19-20: bounded errors on what the planner sees and where the foot lands.
struct NoiseConfig {
  double delta_max = 0.0;  // [m, m/s] bound on |delta| per axis (position, velocity)
  double eta_max = 0.0;    // [m] bound on |eta| per axis
  ErrorDistribution distribution = ErrorDistribution::uniform;

  template <class V>
  void describe(V& v) {
    v.field("delta_max", delta_max, {.unit = "m, m/s", .doc = "observation error bound |delta| (Eq. 20); the state is (position, velocity)", .min = 0.0, .max = 10.0});
    v.field("eta_max", eta_max, {.unit = "m", .doc = "landing error bound |eta| (Eq. 20)", .min = 0.0, .max = 10.0});
    v.field("distribution", distribution, {.unit = "-", .doc = "how errors are drawn within the bounds, independently per step and axis"});
  }
};

// The footstep-level LIP model (backend `lip`), paper Sec. IV in target coordinates.
struct LipConfig {
  double step_period = 0.33;   // [s] set from the robot's timing.swing before the files apply
  double step_limit = 0.4;     // [m] paper Sec. IV-B assumption 1
  Eigen::Vector2d initial_position{0.0, 0.0};  // [m] CoM relative to the target (x, y)
  Eigen::Vector2d initial_velocity{0.0, 0.0};  // [m/s]
  int skip_steps = 0;  // first switches left out of the statistics (the sim's start transient: sim.skip_steps)

  template <class V>
  void describe(V& v) {
    v.field("step_period", step_period, {.unit = "s", .doc = "time between foot switches T (default: the robot's timing.swing)", .min = 0.0, .max = 5.0, .min_exclusive = true});
    v.field("step_limit", step_limit, {.unit = "m", .doc = "largest feasible step |p - x| per axis; beyond it the robot falls (paper Sec. IV-B: 0.4)", .min = 0.0, .max = 5.0, .min_exclusive = true});
    v.field("initial_position", initial_position, {.unit = "m", .doc = "CoM position relative to the target at the first switch (x, y)", .min = -10.0, .max = 10.0});
    v.field("initial_velocity", initial_velocity, {.unit = "m/s", .doc = "CoM velocity at the first switch (x, y)", .min = -10.0, .max = 10.0});
    v.field("skip_steps", skip_steps, {.unit = "", .doc = "first switches left out of the position, velocity and step statistics of every seed", .min = 0.0, .max = 1e6});
  }
};

struct LogConfig {
  int seeds = 1;  // per-step rows are written for the first `seeds` seeds only
  int trace_every = 0;  // [ticks] backend sim: a trace.csv row every this many ticks (0: no trace)
  bool trace_dynamics = false;  // backend sim: trace.csv also carries the whole-body state and ground forces

  template <class V>
  void describe(V& v) {
    v.field("seeds", seeds, {.unit = "", .doc = "how many seeds (from the first) log every step to log.csv; metrics cover all", .min = 0.0, .max = 100000.0});
    v.field("trace_every", trace_every, {.unit = "ticks", .doc = "backend sim: trace.csv (true, estimated, kinematic base state) every this many ticks for the logged seeds; 0 none", .min = 0.0, .max = 1e6});
    v.field("trace_dynamics", trace_dynamics, {.unit = "-", .doc = "backend sim: trace.csv also has the true base orientation, whole-body CoM, centroidal angular momentum, foot positions and ground forces (what tests the LIP), and where the commanded joints put the feet on the true base"});
  }
};

// What a run must show. Unset (~) expectations are not checked.
struct Expectations {
  std::optional<int> min_steps;
  std::optional<double> min_survival_rate;
  std::optional<double> max_survival_rate;
  std::optional<double> max_lateral_velocity;
  std::optional<double> max_typical_window_lateral_velocity;
  std::optional<double> max_lateral_position;
  std::optional<double> max_step;
  std::optional<bool> ball_inside_feasible;
  // Closed-loop claims (backend sim, paper Sec. VI).
  std::optional<int> min_fall_step;
  std::optional<int> max_fall_step;
  std::optional<double> min_peak_lateral_velocity;
  std::optional<double> min_lateral_estimation_error;
  std::optional<double> max_lateral_estimation_error;
  std::optional<double> min_median_landing_error;
  std::optional<double> max_median_landing_error;
  std::optional<double> min_median_landing_error_within_reach;
  std::optional<double> max_median_landing_error_within_reach;
  std::optional<double> min_median_seed_landing_error_within_reach;
  std::optional<double> max_median_seed_landing_error_within_reach;
  std::optional<double> min_touchdown_height_range;

  template <class V>
  void describe(V& v) {
    v.field("min_steps", min_steps, {.unit = "", .doc = "every seed completes at least this many steps", .min = 0.0, .max = 1e9});
    v.field("min_survival_rate", min_survival_rate, {.unit = "", .doc = "fraction of seeds that never exceed the step limit, at least", .min = 0.0, .max = 1.0});
    v.field("max_survival_rate", max_survival_rate, {.unit = "", .doc = "fraction of seeds that survive, at most (a case that must fail)", .min = 0.0, .max = 1.0});
    v.field("max_lateral_velocity", max_lateral_velocity, {.unit = "m/s", .doc = "max |y velocity| at the switches of surviving steps, at most", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("max_typical_window_lateral_velocity", max_typical_window_lateral_velocity, {.unit = "m/s", .doc = "sim: the typical four-step phase path (Fig. 7b): median over every four consecutive switches after sim.skip_steps of their max |y velocity|, at most (worst seed)", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("max_lateral_position", max_lateral_position, {.unit = "m", .doc = "max |y| at the switches of surviving steps, at most", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("max_step", max_step, {.unit = "m", .doc = "largest |p - x| over all steps and axes, at most", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("ball_inside_feasible", ball_inside_feasible, {.unit = "-", .doc = "the Eq. 30 uncertainty ball (lateral axis) lies inside the feasible set: true or false"});
    v.field("min_fall_step", min_fall_step, {.unit = "", .doc = "sim: every seed that fell did so at this step or later (fails if none fell)", .min = 0.0, .max = 1e9});
    v.field("max_fall_step", max_fall_step, {.unit = "", .doc = "sim: every seed that fell did so by this step (fails if none fell)", .min = 0.0, .max = 1e9});
    v.field("min_peak_lateral_velocity", min_peak_lateral_velocity, {.unit = "m/s", .doc = "sim: peak |y velocity| through the completed steps, at least (worst seed: smallest)", .min = 0.0, .max = 100.0});
    v.field("min_lateral_estimation_error", min_lateral_estimation_error, {.unit = "m", .doc = "sim: max |estimated - true base y| through the completed steps, at least (smallest over seeds)", .min = 0.0, .max = 100.0});
    v.field("max_lateral_estimation_error", max_lateral_estimation_error, {.unit = "m", .doc = "sim: max |estimated - true base y| through the completed steps, at most (largest over seeds)", .min = 0.0, .max = 100.0});
    v.field("min_median_landing_error", min_median_landing_error, {.unit = "m", .doc = "sim: median landing error, at least (smallest over seeds)", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("max_median_landing_error", max_median_landing_error, {.unit = "m", .doc = "sim: median landing error, at most (largest over seeds)", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("min_median_landing_error_within_reach", min_median_landing_error_within_reach, {.unit = "m", .doc = "sim: median landing error of the steps before the first target beyond the leg's reach, at least (smallest over seeds)", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("max_median_landing_error_within_reach", max_median_landing_error_within_reach, {.unit = "m", .doc = "sim: the same median, at most (largest over seeds)", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("min_median_seed_landing_error_within_reach", min_median_seed_landing_error_within_reach, {.unit = "m", .doc = "sim: the median seed's median landing error of the steps before the first target beyond reach, at least", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("max_median_seed_landing_error_within_reach", max_median_seed_landing_error_within_reach, {.unit = "m", .doc = "sim: the median seed's same median, at most", .min = 0.0, .max = 100.0, .after_skip = true});
    v.field("min_touchdown_height_range", min_touchdown_height_range, {.unit = "m", .doc = "sim: spread of the true foot heights at the touch-downs, at least (largest over seeds): the feet met the terrain", .min = 0.0, .max = 100.0, .after_skip = true});
  }
};

struct Experiment {
  std::string name;  // empty in a file: the file's name (loader); resolved, always set
  std::string description;
  std::string robot = "mercury";
  std::string backend = "lip";
  std::uint64_t seed = 1;
  int seeds = 1;
  int steps = 100;
  planner::LipPlannerParams planner;  // set from the robot file before the files apply
  LipConfig lip;
  NoiseConfig noise;
  LogConfig log;
  SimRunConfig sim;
  HardwareRunConfig hardware;
  Expectations expect;

  template <class V>
  void describe(V& v) {
    v.field("name", name, {.unit = "-", .doc = "name in the outputs (run directory, summary.json); default the file's name, so a run directory's experiment.yaml keeps its experiment's; not inherited by `extends`"});
    v.field("description", description, {.unit = "-", .doc = "one line for `pab list`", .required = true});
    v.field("robot", robot, {.unit = "-", .doc = "robot name (robots/<name>/robot.yaml)"});
    v.field("backend", backend, {.unit = "-", .doc = "what runs the experiment (`pab list` shows the backends)"});
    v.field("seed", seed, {.unit = "", .doc = "first random seed, at most 2^63 - 1; seed k of M uses seed + k (--seed overrides)", .min = 0.0});
    v.field("seeds", seeds, {.unit = "", .doc = "number of seeds M (independent error realisations)", .min = 1.0, .max = 1000000.0});
    v.field("steps", steps, {.unit = "", .doc = "footsteps per seed N", .min = 1.0, .max = 100000000.0});
    v.field("planner", planner, {.doc = "LIP velocity-reversal planner (default: the robot's)"});
    v.field("lip", lip, {.doc = "footstep-level LIP model (backend lip)"});
    v.field("noise", noise, {.doc = "bounded observation and landing errors (Eq. 19-20)"});
    v.field("log", log, {.doc = "what log.csv holds"});
    v.field("sim", sim, {.doc = "closed loop on the ODE simulator (backend sim)"});
    v.field("hardware", hardware, {.doc = "closed loop on a robot over UDP (backend hardware; `pab bridge` emulates one)"});
    v.field("expect", expect, {.doc = "what the run must show; `pab run` exits 1 if any fails"});
  }
};

// Which planner axis the one-axis uncertainty analysis looks at: lateral (y),
// as in the paper's Fig. 5 and 7 (see planner/uncertainty.hpp).
inline constexpr int kAnalysisAxis = 1;

// The experiment as input to the uncertainty analysis (`pab analyze
// uncertainty` can take an experiment): planner height, t' and kappa of the
// lateral axis, the LIP step period and step limit, and the noise bounds.
planner::UncertaintyParams uncertaintyParams(const Experiment& experiment);
planner::ErrorBounds errorBounds(const Experiment& experiment);

// The Eq. 30 ball for `bounds` against the feasible set: metrics
// analysis_ball_radius, analysis_feasible_radius, analysis_ball_inside_feasible
// (what `expect.ball_inside_feasible` checks), for every backend alike.
void setBallMetrics(Metrics& metrics, const planner::UncertaintyAnalysis& analysis,
                    const planner::ErrorBounds& bounds);

}  // namespace pab::runner
