// Backend `sim` of `pab run` (SimStepBackend, declared in sim_backend.hpp):
// the closed-loop tick loop per seed, one log row per completed step, and
// the experiment's metrics over the seeds. With --jobs the seeds run in
// worker processes (sim_backend_workers.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "backends/closed_loop_setup.hpp"
#include "backends/landing_error_columns.hpp"
#include "backends/phase_path_window.hpp"
#include "backends/sim_backend.hpp"
#include "backends/sim_terrain.hpp"
#include "backends/sim_seed_outcome.hpp"
#include "backends/sim_seed_stats.hpp"
#include "common/input_error.hpp"
#include "common/median.hpp"
#include "common/no_data.hpp"
#include "control/biped.hpp"
#include "control/fall_detector.hpp"
#include "control/step_metrics.hpp"
#include "control/walking_controller.hpp"
#include "estimation/estimator.hpp"
#include "estimation/orientation.hpp"
#include "experiment.hpp"
#include "model/kinematics.hpp"
#include "model/urdf_loader.hpp"
#include "planner/uncertainty.hpp"
#include "robot_config.hpp"

namespace pab::runner {

struct SimStepBackend::Setup {
  Experiment experiment;
  LoadedRobot robot;
  control::WalkingControllerParams controller;
  SimBackendParams sim;
};

SimStepBackend::SimStepBackend(const Experiment& experiment) : setup_(std::make_unique<Setup>()) {
  Setup& s = *setup_;
  s.experiment = experiment;
  ClosedLoopSetup loop = makeClosedLoopSetup(experiment, experiment.sim.swing_adjustment);
  s.robot = std::move(loop.robot);
  s.controller = std::move(loop.controller);
  s.sim = std::move(loop.sim);
  s.sim.sim.terrain = makeTerrainGrid(experiment.sim.terrain);  // built once, shared by the seeds
}

SimStepBackend::~SimStepBackend() = default;

std::vector<LogColumn> SimStepBackend::columns() const {
  std::vector<LogColumn> columns{{"seed", "", "seed of this row", setup_->experiment.seed},
          {"step", "", "completed step, 1, 2, ..."},
          {"t", "s", "touch-down time"},
          {"swing", "", "swing leg: 0 right, 1 left"},
          {"planned_x", "m", "planner's landing location x (world); the default landing when the swing ended before the mid-swing plan"},
          {"planned_y", "m", "planner's landing location y"},
          {"foot_x", "m", "actual swing foot x at touch-down (ground truth)"},
          {"foot_y", "m", "actual swing foot y at touch-down"},
          {"landing_error", "m", "|planned - actual| in x-y; nan when the swing ended before the mid-swing plan"},
          {"com_x", "m", "base (the planner's CoM) x at the switch, ground truth"},
          {"com_y", "m", "base y at the switch"},
          {"com_vx", "m/s", "base x velocity at the switch"},
          {"com_vy", "m/s", "base y velocity at the switch"},
          {"est_com_vy", "m/s", "estimated base y velocity at the switch"},
          {"predicted_vy", "m/s", "planner's mid-swing prediction of the switch y velocity"},
          {"beyond_reach", "", "1 when the planner's step went past the outer step limits (x or y), else 0"},
          {"planned_z", "m", "foot frame height the swing's IK aimed at: the stance foot's, as estimated"},
          {"foot_z", "m", "actual swing foot frame height at touch-down (ground truth)"}};
  for (LogColumn& c : lateralErrorPartColumns(true)) columns.push_back(std::move(c));
  return columns;
}

// trace.csv's phase column documents these numbers.
static_assert(static_cast<int>(control::WalkPhase::JointInit) == 0 &&
              static_cast<int>(control::WalkPhase::TouchDownTransition) == 6);

std::vector<LogColumn> SimStepBackend::traceColumns() const {
  if (setup_->experiment.log.trace_every <= 0) return {};
  std::vector<LogColumn> columns = {{"seed", "", "seed of this row", setup_->experiment.seed},
                                    {"t", "s", "time since start"},
                                    {"phase", "",
                                     "walking phase (control::WalkPhase): 0 joint init, 1 lift-up, 2 standing with "
                                     "the base held, 3 double support, 4 lift-off transition, 5 swing, 6 touch-down "
                                     "transition"}};
  // Fig. 6's quantities, each as x, y, z: the true base, what the planner
  // sees, the kinematics-only base and the CoM the kinematics computes.
  const auto xyz = [&](const std::string& prefix, const char* unit, const std::string& what) {
    for (const char* axis : {"x", "y", "z"}) columns.push_back({prefix + axis, unit, what + " " + axis});
  };
  xyz("", "m", "true base");
  xyz("v", "m/s", "true base velocity");
  xyz("est_", "m", "estimated base (what the planner sees)");
  xyz("est_v", "m/s", "estimated base velocity");
  xyz("kin_", "m", "kinematics-only base (Fig. 6)");
  xyz("kin_v", "m/s", "kinematics-only base velocity");
  xyz("kin_com_", "m", "whole-body CoM of the model at the kinematics-only state (Fig. 6(a))");
  if (!setup_->experiment.log.trace_dynamics) return columns;
  const std::vector<LogColumn> dynamics = {
      {"roll", "rad", "true base roll (Z-Y-X Euler angles)"},
      {"pitch", "rad", "true base pitch"},
      {"yaw", "rad", "true base yaw"},
      {"com_x", "m", "true whole-body CoM x (the simulated masses)"},
      {"com_y", "m", "true whole-body CoM y"},
      {"com_z", "m", "true whole-body CoM z"},
      {"com_vx", "m/s", "true whole-body CoM x velocity"},
      {"com_vy", "m/s", "true whole-body CoM y velocity"},
      {"com_vz", "m/s", "true whole-body CoM z velocity"},
      {"ang_mom_x", "N m s", "true angular momentum about the CoM, x (world)"},
      {"ang_mom_y", "N m s", "true angular momentum about the CoM, y"},
      {"ang_mom_z", "N m s", "true angular momentum about the CoM, z"},
      {"right_foot_x", "m", "true right foot frame x"},
      {"right_foot_y", "m", "true right foot frame y"},
      {"right_foot_z", "m", "true right foot frame z"},
      {"left_foot_x", "m", "true left foot frame x"},
      {"left_foot_y", "m", "true left foot frame y"},
      {"left_foot_z", "m", "true left foot frame z"},
      {"right_fx", "N", "ground force on the right foot, x (world)"},
      {"right_fy", "N", "ground force on the right foot, y"},
      {"right_fz", "N", "ground force on the right foot, z"},
      {"left_fx", "N", "ground force on the left foot, x"},
      {"left_fy", "N", "ground force on the left foot, y"},
      {"left_fz", "N", "ground force on the left foot, z"},
      {"cmd_right_foot_x", "m", "right foot frame x where the commanded joints put it on the true base"},
      {"cmd_right_foot_y", "m", "commanded right foot frame y (the same)"},
      {"cmd_right_foot_z", "m", "commanded right foot frame z (the same)"},
      {"cmd_left_foot_x", "m", "left foot frame x where the commanded joints put it on the true base"},
      {"cmd_left_foot_y", "m", "commanded left foot frame y (the same)"},
      {"cmd_left_foot_z", "m", "commanded left foot frame z (the same)"}};
  columns.insert(columns.end(), dynamics.begin(), dynamics.end());
  return columns;
}

namespace {

// The trace_dynamics columns of one row, in traceColumns() order.
void appendDynamics(const sim::GroundTruth& truth, const SimBackend& backend, std::vector<double>& row) {
  const Eigen::Quaterniond base(truth.q[3], truth.q[4], truth.q[5], truth.q[6]);
  const Eigen::Vector3d rpy = estimation::rollPitchYaw(base.normalized().toRotationMatrix());
  for (const Eigen::Vector3d* v : {&rpy, &truth.com, &truth.com_velocity, &truth.angular_momentum})
    row.insert(row.end(), v->data(), v->data() + 3);
  for (const auto* m : {&truth.foot_position, &truth.contact_force})
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3d c = m->col(backend.footColumn(side));
      row.insert(row.end(), c.data(), c.data() + 3);
    }
}

// The feet where the commanded joints put them on the true base pose: set
// beside the true feet, what the servos and the swing's timing leave out.
class CommandedFeet {
 public:
  CommandedFeet(const model::Model& model, const control::BipedDefinition& biped)
      : model_(model), data_(model), biped_(control::resolve(model, biped)), q_(model.nq) {}
  void append(const sim::GroundTruth& truth, const JointCommand& command, std::vector<double>& row) {
    q_.head<7>() = truth.q.head<7>();
    q_.tail(model_.nj) = command.q_desired;
    model::forwardKinematics(model_, data_, q_);
    for (control::Side side : control::kSides) {
      const Eigen::Vector3d& p = model::framePosition(data_, biped_.leg(side).foot_frame);
      row.insert(row.end(), p.data(), p.data() + 3);
    }
  }

 private:
  const model::Model& model_;
  model::Data data_;
  control::ResolvedBiped biped_;
  Eigen::VectorXd q_;
};

}  // namespace

SimStepBackend::SeedOutcome SimStepBackend::runSeed(const model::Model& model, int k, const RunControl& control,
                                                    const std::function<void()>& step_done) const {
  const Setup& s = *setup_;
  const Experiment& e = s.experiment;
  SeedOutcome out;
  const double release = s.controller.state_machine.startup.release_time;
  SimBackendParams sp = s.sim;
  sp.sim.seed = e.seed + static_cast<std::uint64_t>(k);
  sp.push = releasePush(e.sim.release_push.impulse, e.sim.release_push.duration, release, sp.sim.seed);
  if (e.sim.hold_base) sp.spring.release_time = std::numeric_limits<double>::infinity();
  SimBackend backend(sim::parseRobotDescription(s.robot.urdf_text, s.robot.urdf_path, sp.sim.ankles,
                                                sp.sim.model_mismatch),
                     sp);
  auto estimator = estimation::makeEstimator(estimatorMode(e.sim.estimator), model,
                                             estimatorParams(s.robot.config), backend.groundTruth());
  control::WalkingController controller(model, s.controller, *estimator);
  std::optional<HeightGridGroundMap> ground_map;
  if (e.sim.terrain_aware && sp.sim.terrain) controller.setGroundMap(&ground_map.emplace(*sp.sim.terrain));
  backend.place(model, controller.startConfiguration());
  SensorData sensors = backend.makeSensorData();
  control::FallDetector fall(s.controller.fall);
  control::StepMetrics metrics;
  const double until = release + runTimeBound(s.controller.state_machine.walk, e.steps);
  SeedStats stats(static_cast<std::size_t>((until - release) / s.sim.sim.world.time_step) + 1);
  const bool traced = trace_ != nullptr && k < e.log.seeds;
  CommandedFeet commanded_feet(model, s.controller.biped);
  long tick = 0;
  while (backend.simulator().time() < until && !control.stopRequested()) {
    backend.read(sensors);
    const JointCommand& command = controller.update(sensors);
    backend.write(command);
    const estimation::RobotState& est = controller.state();
    const sim::GroundTruth& before = backend.simTruth();  // the state the estimate is for
    if (sensors.time >= release) stats.tick(before.q[1], before.v[1], est.q[1], est.v[1]);
    if (traced && tick++ % e.log.trace_every == 0) {
      std::vector<double>& row = out.trace_rows.emplace_back(
          std::initializer_list<double>{static_cast<double>(k), sensors.time,
                                        static_cast<double>(controller.phase().phase)});
      // The model CoM sits at the same offset from the kinematics-only base
      // as from the estimate: every estimator computes it on its joints.
      const Eigen::Vector3d kinematic_com = est.model_com - est.q.head<3>() + est.kinematic_base_position;
      for (const Eigen::Vector3d& v :
           {Eigen::Vector3d(before.q.head<3>()), Eigen::Vector3d(before.v.head<3>()), Eigen::Vector3d(est.q.head<3>()),
            Eigen::Vector3d(est.v.head<3>()), est.kinematic_base_position, est.kinematic_base_velocity, kinematic_com})
        row.insert(row.end(), v.data(), v.data() + 3);
      if (e.log.trace_dynamics) {
        appendDynamics(before, backend, row);
        commanded_feet.append(before, command, row);
      }
    }
    backend.advance();
    const sim::GroundTruth& truth = backend.simTruth();
    if (controller.stepCompleted()) {
      const control::StepRecord& r = controller.lastStep();
      // As StepSummary's within-reach landing errors: the first planned step
      // past the outer limits after sim.skip_steps ends the walking within reach.
      if (static_cast<int>(metrics.samples().size()) >= e.sim.skip_steps && r.planned &&
          (r.beyond_reach[0] || r.beyond_reach[1]))
        stats.reachLost();
      stats.switchSample(truth.v[1]);  // the switch sample ends this step's phase path
      stats.stepCompleted();
      metrics.add(r, truth.foot_position.col(backend.footColumn(control::index(r.swing))), truth.q.head<2>(),
                  truth.v.head<2>());
      const control::StepSample& m = metrics.samples().back();
      if (k < e.log.seeds) {
        out.log_rows.push_back({static_cast<double>(k), static_cast<double>(r.step), r.time,
                                static_cast<double>(control::index(r.swing)), r.planned_landing.x(),
                                r.planned_landing.y(), m.actual_foot.x(), m.actual_foot.y(), m.landing_error,
                                m.actual_com_position.x(), m.actual_com_position.y(), m.actual_com_velocity.x(),
                                m.actual_com_velocity.y(), r.com_velocity.y(), r.predicted_com_velocity.y(),
                                r.beyond_reach[0] || r.beyond_reach[1] ? 1.0 : 0.0, r.planned_landing_height,
                                m.actual_foot.z()});
        appendLateralErrorParts(r, estimationPartY(m), out.log_rows.back());
      }
      if (static_cast<int>(metrics.samples().size()) > e.sim.skip_steps) {
        out.n.max_y = std::max(out.n.max_y, std::abs(m.actual_com_position.y() - controller.plannerParams().target.y()));
        out.n.max_step = std::max({out.n.max_step, std::abs(m.actual_foot.x() - m.actual_com_position.x()),
                                   std::abs(m.actual_foot.y() - m.actual_com_position.y())});
      }
      if (step_done) step_done();
    }
    if (fall.check(truth.q, backend.simulator().time(), controller.phase().steps)) break;
    if (controller.phase().steps >= e.steps) break;
  }
  const control::StepSummary summary = metrics.summarize(e.sim.skip_steps);
  SeedOutcome::Numbers& n = out.n;
  if (static_cast<int>(metrics.samples().size()) <= e.sim.skip_steps) n.max_y = n.max_step = kNoData;
  n.steps = static_cast<double>(controller.phase().steps);
  n.survived = !fall.status().fallen && n.steps >= e.steps ? 1.0 : 0.0;
  n.fallen = fall.status().fallen ? 1.0 : 0.0;
  const bool short_of_steps = !fall.status().fallen && n.steps < e.steps;
  n.interrupted = short_of_steps && control.stopRequested() ? 1.0 : 0.0;
  if (short_of_steps && !control.stopRequested())
    std::fprintf(stderr, "pab: seed %llu stopped at the run's time limit, %.2f s after the release (twice the nominal step period per step), with %.0f of %d steps\n",
                 static_cast<unsigned long long>(sp.sim.seed), until - release, n.steps, e.steps);
  if (fall.status().fallen) {
    n.fall_time = fall.status().time;
    n.fall_step = static_cast<double>(fall.status().step);
  }
  n.peak_ydot = stats.peakLateralVelocity();
  n.max_estimation = stats.maxLateralEstimationError();
  n.observation_nominal = stats.observationErrorMedianWithinReach();
  n.observation_high = stats.observationErrorQuantile(kHighQuantile);
  n.observation_max = stats.maxObservationError();
  n.median_landing = summary.median_landing_error;
  n.median_landing_estimated = summary.median_landing_error_estimated;
  n.median_landing_within_reach = summary.median_landing_error_within_reach;
  std::vector<double> landing, abs_ydot;
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  for (std::size_t i = static_cast<std::size_t>(e.sim.skip_steps); i < metrics.samples().size(); ++i) {
    landing.push_back(metrics.samples()[i].landing_error);
    abs_ydot.push_back(std::abs(metrics.samples()[i].actual_com_velocity.y()));
    lowest = std::min(lowest, metrics.samples()[i].actual_foot.z());
    highest = std::max(highest, metrics.samples()[i].actual_foot.z());
  }
  n.touchdown_height_range = landing.empty() ? kNoData : highest - lowest;
  rmsLateralErrorParts(metrics.samples(), static_cast<std::size_t>(e.sim.skip_steps), n.rms_y_error_parts);
  n.high_landing = quantile(landing, kHighQuantile);
  n.max_ydot = summary.max_lateral_velocity;
  n.typical_window_ydot = typicalWindowPeak(abs_ydot);
  // The same over every tick: a window of four steps' peaks spans four whole steps.
  const std::vector<double>& step_peaks = stats.stepPeakLateralVelocities();
  const std::vector<double> walking_peaks(
      step_peaks.begin() + std::min(step_peaks.size(), static_cast<std::size_t>(e.sim.skip_steps)), step_peaks.end());
  n.max_ydot_ticks = walking_peaks.empty() ? kNoData : *std::max_element(walking_peaks.begin(), walking_peaks.end());
  n.typical_window_ydot_ticks = typicalWindowPeak(walking_peaks);
  n.max_landing = summary.max_landing_error;
  n.cadence = summary.cadence;
  n.qp_solved = static_cast<double>(controller.qpCounts().solved);
  n.qp_condensed = static_cast<double>(controller.qpCounts().condensed);
  n.qp_failures = static_cast<double>(controller.qpCounts().qp_failed + controller.qpCounts().bad_input +
                                      controller.qpCounts().singular_contact);
  return out;
}

Metrics SimStepBackend::run(LogSink& log, const RunControl& control) {
  const Setup& s = *setup_;
  const Experiment& e = s.experiment;
  const model::Model model = buildControllerModel(s.robot, s.sim.sim.actuators);

  const std::uint64_t total = static_cast<std::uint64_t>(e.steps) * static_cast<std::uint64_t>(e.seeds);
  std::uint64_t done = 0;
  std::vector<SeedOutcome> outcomes(static_cast<std::size_t>(e.seeds));
  std::vector<bool> have(static_cast<std::size_t>(e.seeds), false);
  const int workers = std::clamp(control.jobs, 1, e.seeds);
  if (workers == 1) {
    const auto step_done = [&] {
      if (control.progress) control.progress(++done, total);
    };
    for (int k = 0; k < e.seeds && !control.stopRequested(); ++k) {
      outcomes[static_cast<std::size_t>(k)] = runSeed(model, k, control, step_done);
      have[static_cast<std::size_t>(k)] = true;
    }
  } else {
    runSeedsInWorkers(model, workers, control, outcomes, have, done, total);
  }

  // Seeds in order, as one process would have run them: identical logs and
  // metrics. Statistics over seeds take the worst (or best) seed; a seed
  // without data for one (it fell before the step it needs) makes it no data.
  int survived = 0, min_steps = std::numeric_limits<int>::max(), seeds_run = 0;
  double max_ydot_ticks = 0.0, typical_window_ydot_ticks = 0.0;
  double max_ydot = 0.0, typical_window_ydot = 0.0, max_y = 0.0, max_step = 0.0, worst_median = 0.0, max_landing = 0.0, cadence = 0.0, touchdown_height_range = 0.0;
  double worst_median_estimated = 0.0;
  double worst_median_within_reach = 0.0, min_median_within_reach = std::numeric_limits<double>::infinity();
  double first_fall_time = -1.0, first_fall_step = -1.0;
  double min_fall_step = -1.0, max_fall_step = -1.0;
  double min_peak_ydot = std::numeric_limits<double>::infinity(), max_estimation = 0.0;
  double min_estimation = std::numeric_limits<double>::infinity(), min_median = std::numeric_limits<double>::infinity();
  double nominal_observation = 0.0, high_observation = 0.0, max_observation = 0.0;
  double high_landing = 0.0;
  double qp_failures = 0, qp_solved = 0, qp_condensed = 0;
  double rms_y_error_parts[kLateralErrorPartNames.size()] = {};
  std::vector<double> seed_typical_window_ydot;  // per seed, for the median seed
  std::vector<double> seed_median_within_reach;   // per seed, for the median seed
  const auto worst = [](double& acc, double v) { acc = std::isnan(acc) || std::isnan(v) ? kNoData : std::max(acc, v); };
  const auto best = [](double& acc, double v) { acc = std::isnan(acc) || std::isnan(v) ? kNoData : std::min(acc, v); };
  for (int k = 0; k < e.seeds; ++k) {
    if (!have[static_cast<std::size_t>(k)]) break;  // interrupted: the seeds before it
    const SeedOutcome& o = outcomes[static_cast<std::size_t>(k)];
    for (const auto& r : o.trace_rows)
      if (trace_) trace_->row(r);
    for (const auto& r : o.log_rows) log.row(r);
    const SeedOutcome::Numbers& n = o.n;
    // The seed the user interrupted neither survived nor failed: its rows
    // are in the log, its numbers in no statistic, and neither are those of
    // the seeds after it (with --jobs, other workers may have finished some:
    // one process would not have run them).
    if (n.interrupted > 0.0) break;
    ++seeds_run;
    min_steps = std::min(min_steps, static_cast<int>(n.steps));
    if (n.survived > 0.0) ++survived;
    // The earliest fall in time (ties: the lower step), not the first seed
    // in order that fell: the worst seed, as every statistic here.
    if (n.fallen > 0.0 && (first_fall_time < 0.0 || n.fall_time < first_fall_time ||
                           (n.fall_time == first_fall_time && n.fall_step < first_fall_step))) {
      first_fall_time = n.fall_time;
      first_fall_step = n.fall_step;
    }
    if (n.fallen > 0.0) {
      min_fall_step = min_fall_step < 0.0 ? n.fall_step : std::min(min_fall_step, n.fall_step);
      max_fall_step = std::max(max_fall_step, n.fall_step);
    }
    best(min_peak_ydot, n.peak_ydot);
    worst(max_estimation, n.max_estimation);
    best(min_estimation, n.max_estimation);
    best(min_median, n.median_landing);
    worst(worst_median_within_reach, n.median_landing_within_reach);
    best(min_median_within_reach, n.median_landing_within_reach);
    worst(nominal_observation, n.observation_nominal);
    worst(high_observation, n.observation_high);
    worst(max_observation, n.observation_max);
    worst(high_landing, n.high_landing);
    worst(max_ydot, n.max_ydot);
    worst(typical_window_ydot, n.typical_window_ydot);
    seed_typical_window_ydot.push_back(n.typical_window_ydot);
    seed_median_within_reach.push_back(n.median_landing_within_reach);
    worst(max_ydot_ticks, n.max_ydot_ticks);
    worst(typical_window_ydot_ticks, n.typical_window_ydot_ticks);
    worst(max_y, n.max_y);
    worst(max_step, n.max_step);
    worst(worst_median, n.median_landing);
    worst(worst_median_estimated, n.median_landing_estimated);
    worst(max_landing, n.max_landing);
    worst(touchdown_height_range, n.touchdown_height_range);
    for (std::size_t p = 0; p < kLateralErrorPartNames.size(); ++p) worst(rms_y_error_parts[p], n.rms_y_error_parts[p]);
    cadence += n.cadence;
    qp_solved += n.qp_solved;
    qp_condensed += n.qp_condensed;
    qp_failures += n.qp_failures;
  }
  if (seeds_run == 0) {  // interrupted before the first seed finished
    for (double* v : {&max_ydot, &typical_window_ydot, &max_ydot_ticks, &typical_window_ydot_ticks, &max_y, &max_step, &worst_median, &max_landing, &cadence, &touchdown_height_range,
                      &worst_median_estimated, &worst_median_within_reach, &min_median_within_reach, &min_peak_ydot,
                      &max_estimation, &min_estimation, &min_median, &nominal_observation, &high_observation,
                      &max_observation, &high_landing})
      *v = kNoData;
    for (double& v : rms_y_error_parts) v = kNoData;
  }
  Metrics m;
  m.set("seeds_run", seeds_run);
  m.set("min_steps_completed", seeds_run > 0 ? min_steps : 0);
  m.set("survival_rate", seeds_run > 0 ? static_cast<double>(survived) / seeds_run : kNoData);
  m.set("max_abs_ydot", max_ydot);
  // Fig. 7(b)'s four-step phase path, typical rather than chosen
  // (phase_path_window.hpp): worst seed.
  m.set("typical_window_abs_ydot", typical_window_ydot);
  // The same of the median seed (as the lip backend's): where a run of the
  // experiment typically lands, when one seed's is a draw. Seeds with no
  // window (a fall before one) do not count; no data if none has one.
  m.set("median_seed_typical_window_abs_ydot", median(seed_typical_window_ydot));
  // Both from the true base at every tick after sim.skip_steps rather than at
  // the switches: the continuous phase path (Fig. 7(b) draws it), whose
  // velocity between the switches the samples miss; the switch samples are
  // among its ticks, so neither is below its switch-sampled twin. Worst seed.
  m.set("max_abs_ydot_ticks", max_ydot_ticks);
  m.set("typical_window_abs_ydot_ticks", typical_window_ydot_ticks);
  m.set("max_abs_y", max_y);
  m.set("max_step", max_step);
  m.set("median_landing_error", worst_median);
  m.set("median_landing_error_estimated", worst_median_estimated);
  m.set("max_landing_error", max_landing);
  m.set("cadence", cadence / std::max(seeds_run, 1));
  // The terrain under the feet: spread of the true foot-frame heights at the
  // touch-downs after sim.skip_steps (0.1 mm on the floor, the bumps on terrain).
  m.set("touchdown_height_range", touchdown_height_range);
  // The lateral landing error's parts (log.csv's y_error_ columns), each the
  // RMS over the planned steps after sim.skip_steps: worst seed.
  for (std::size_t p = 0; p < kLateralErrorPartNames.size(); ++p)
    m.set(std::string("rms_") + kLateralErrorPartNames[p], rms_y_error_parts[p]);
  m.set("wbdc_solved", static_cast<double>(qp_solved));
  m.set("wbdc_condensed", static_cast<double>(qp_condensed));
  m.set("wbdc_failures", static_cast<double>(qp_failures));
  m.set("first_fall_step", first_fall_step);
  m.set("first_fall_time", first_fall_time);
  m.set("min_fall_step", min_fall_step);
  m.set("max_fall_step", max_fall_step);
  m.set("min_peak_abs_ydot", min_peak_ydot);
  m.set("max_lateral_estimation_error", max_estimation);
  m.set("min_lateral_estimation_error", min_estimation);
  m.set("min_median_landing_error", min_median);
  // The landing error of the steps the planner could still ask of the leg
  // (StepSummary::median_landing_error_within_reach): the paper's case 1
  // figure describes the steps before the fall, not the fall itself.
  m.set("median_landing_error_within_reach", worst_median_within_reach);
  m.set("min_median_landing_error_within_reach", min_median_within_reach);
  // The same of the median seed: a run's value is the median of the two to
  // four steps before its fall, one draw of a spread (case1-seeds).
  m.set("median_seed_landing_error_within_reach", median(seed_median_within_reach));
  // The paper's analysis fed with what this run measured (Sec. VI: "with a
  // state observation error of 2 mm and nominal foot landing locations of
  // 0.015 m, our uncertainty analysis predicts a stable walking behavior"):
  // nominal = median over the walking ticks / steps within reach, i.e. before
  // the first step planned beyond the leg's reach (sim_seed_stats.hpp; the
  // landing median is StepMetrics' within-reach one), worst seed. A run that
  // falls is judged by how it walked, not by its fall: fed with the fall's
  // errors the ball would leave the feasible set whatever the walking was.
  // The ball fed with the 90th percentiles (over the whole run) is reported
  // beside it.
  m.set("nominal_observation_error", nominal_observation);
  m.set("p90_observation_error", high_observation);
  m.set("max_observation_error", max_observation);
  m.set("nominal_landing_error", worst_median_within_reach);  // the worst seed's median
  m.set("p90_landing_error", high_landing);
  const planner::UncertaintyAnalysis analysis = planner::analyzeUncertainty(uncertaintyParams(e));
  setBallMetrics(m, analysis, {nominal_observation, worst_median_within_reach});
  m.set("analysis_p90_ball_radius", planner::ballBounds(analysis, {high_observation, high_landing}).radius);
  // And with the largest errors of the run (max over the walking ticks and
  // the steps after sim.skip_steps): the worst case Eq. 30 is a bound for.
  m.set("analysis_max_ball_radius", planner::ballBounds(analysis, {max_observation, max_landing}).radius);
  return m;
}
}  // namespace pab::runner
