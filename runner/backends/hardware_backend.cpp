#include "backends/hardware_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "backends/closed_loop_setup.hpp"
#include "backends/landing_error_columns.hpp"
#include "backends/hardware_link.hpp"
#include "backends/sim_seed_stats.hpp"
#include "backends/tick_times.hpp"
#include "control/fall_detector.hpp"
#include "control/step_metrics.hpp"
#include "control/walking_controller.hpp"
#include "estimation/estimator.hpp"
#include "estimation/mocap_estimator.hpp"
#include "experiment.hpp"

namespace pab::runner {

namespace {

// The robot's packet shape: its actuated joints, and the MoCap LEDs the
// estimator reads (robot.yaml sim.mocap.leds, or the URDF frames matching the
// LED pattern, as the simulator and the estimator resolve them).
hardware::PacketShape packetShape(const RobotConfig& robot, const model::Model& model) {
  const estimation::EstimatorParams ep = estimatorParams(robot);
  const std::size_t leds =
      ep.mocap.led_frames.empty() ? estimation::ledFramesMatching(model, ep.mocap.led_name_pattern).size()
                                  : ep.mocap.led_frames.size();
  return {static_cast<int>(robot.actuated_joints.size()), static_cast<int>(leds)};
}

HardwareLinkParams linkParams(const HardwareRunConfig& h, double control_rate) {
  HardwareLinkParams p;
  p.robot = {h.host, static_cast<std::uint16_t>(h.port)};
  p.local_port = static_cast<std::uint16_t>(h.local_port);
  p.time_step = 1.0 / control_rate;
  p.timeout = h.timeout;
  p.connect_timeout = h.connect_timeout;
  p.hello_period = h.hello_period;
  p.resend_periods = h.resend_periods;
  return p;
}

}  // namespace

struct HardwareStepBackend::State {
  State(const Experiment& e, ClosedLoopSetup s)
      : experiment(e),
        setup(std::move(s)),
        model(buildControllerModel(setup.robot, setup.sim.sim.actuators)),
        estimator(estimation::makeEstimator(estimatorMode(e.hardware.estimator), model,
                                            estimatorParams(setup.robot.config))),
        controller(model, setup.controller, *estimator),
        link(linkParams(e.hardware, setup.robot.config.timing.control_rate), packetShape(setup.robot.config, model)) {}
  Experiment experiment;
  ClosedLoopSetup setup;
  model::Model model;
  std::unique_ptr<estimation::Estimator> estimator;
  control::WalkingController controller;
  HardwareLink link;
};

HardwareStepBackend::HardwareStepBackend(const Experiment& experiment)
    : state_(std::make_unique<State>(experiment, makeClosedLoopSetup(experiment, experiment.hardware.swing_adjustment))) {
  std::fprintf(stderr, "hardware: connecting to the robot at %s:%d ...\n", experiment.hardware.host.c_str(),
               experiment.hardware.port);
  state_->link.connect();
  std::fprintf(stderr, "hardware: the robot answered (its clock read %.6f s: run times count from there)\n",
               state_->link.stats().time_origin);
}

HardwareStepBackend::~HardwareStepBackend() = default;

std::vector<LogColumn> HardwareStepBackend::columns() const {
  std::vector<LogColumn> columns{{"step", "", "completed step, 1, 2, ..."},
          {"t", "s", "touch-down time (robot clock, from its first sensor packet)"},
          {"swing", "", "swing leg: 0 right, 1 left"},
          {"planned_x", "m", "planner's landing location x (world, estimated frame)"},
          {"planned_y", "m", "planner's landing location y"},
          {"foot_x", "m", "estimated swing foot x at touch-down"},
          {"foot_y", "m", "estimated swing foot y at touch-down"},
          {"landing_error_estimated", "m", "|planned - estimated foot| in x-y"},
          {"com_x", "m", "estimated base (the planner's CoM) x at the switch"},
          {"com_y", "m", "estimated base y at the switch"},
          {"com_vx", "m/s", "estimated base x velocity at the switch"},
          {"com_vy", "m/s", "estimated base y velocity at the switch"},
          {"predicted_vy", "m/s", "planner's mid-swing prediction of the switch y velocity"},
          {"beyond_reach", "", "1 when the planner's step went past the outer step limits (x or y), else 0"},
          {"planned_z", "m", "foot frame height the swing's IK aimed at: the stance foot's, as estimated"},
          {"foot_z", "m", "estimated swing foot frame height at touch-down"}};
  for (LogColumn& c : lateralErrorPartColumns(false)) columns.push_back(std::move(c));
  return columns;
}

Metrics HardwareStepBackend::run(LogSink& log, const RunControl& control) {
  State& s = *state_;
  cut_short_.clear();
  const Experiment& e = s.experiment;
  HardwareLink& link = s.link;
  control::WalkingController& controller = s.controller;
  const double release = s.setup.controller.state_machine.startup.release_time;
  const double until = release + runTimeBound(s.setup.controller.state_machine.walk, e.steps);

  SensorData sensors = link.makeSensorData();
  control::FallDetector fall(s.setup.controller.fall);
  control::StepMetrics metrics;
  // One sample per tick when the robot's clock advances a control period per packet.
  TickTimes tick_us(static_cast<std::size_t>(until / link.timeStep()) + 16);
  std::vector<double> row;  // one log row, reused: no allocation per step
  row.reserve(columns().size());
  bool link_lost = false;
  double link_lost_time = -1.0, last_time = 0.0;
  std::string link_lost_reason;
  std::uint64_t done = 0;
  try {
    for (;;) {
      link.read(sensors);
      last_time = sensors.time;
      if (sensors.time >= until || control.stopRequested()) break;
      const auto start = std::chrono::steady_clock::now();
      const JointCommand& command = controller.update(sensors);
      tick_us.add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
      link.write(command);
      link.advance();
      const estimation::RobotState& est = controller.state();
      if (controller.stepCompleted()) {
        const control::StepRecord& r = controller.lastStep();
        metrics.add(r, r.foot_position, est.q.head<2>(), est.v.head<2>());
        const control::StepSample& m = metrics.samples().back();
        row.assign({static_cast<double>(r.step), r.time, static_cast<double>(control::index(r.swing)),
                    r.planned_landing.x(), r.planned_landing.y(), r.foot_position.x(), r.foot_position.y(),
                    m.landing_error, r.com_position.x(), r.com_position.y(), r.com_velocity.x(), r.com_velocity.y(),
                    r.predicted_com_velocity.y(), r.beyond_reach[0] || r.beyond_reach[1] ? 1.0 : 0.0,
                    r.planned_landing_height, r.foot_position.z()});
        appendLateralErrorParts(r, std::nullopt, row);
        log.row(row);
        if (control.progress) control.progress(++done, static_cast<std::uint64_t>(e.steps));
      }
      if (fall.check(est.q, sensors.time, controller.phase().steps)) break;
      if (controller.phase().steps >= e.steps) break;
    }
  } catch (const LinkLost& lost) {
    link_lost = true;
    link_lost_time = last_time;
    link_lost_reason = lost.what();
    std::fprintf(stderr, "hardware: %s; the run ends at t = %.4f s\n", lost.what(), last_time);
    char at[48];
    std::snprintf(at, sizeof at, " at t = %.4f s", last_time);
    cut_short_ = "link lost" + std::string(at) + ": " + lost.what();
  } catch (...) {  // a failed log write, say: the robot is let go now, not at destruction
    link.goodbye();
    throw;
  }
  link.goodbye();

  const control::StepSummary summary = metrics.summarize(e.hardware.skip_steps);
  const long steps = controller.phase().steps;
  const bool fallen = fall.status().fallen;
  Metrics m;
  m.set("min_steps_completed", static_cast<double>(steps));
  m.set("survival_rate", !fallen && !link_lost && steps >= e.steps ? 1.0 : 0.0);
  m.set("first_fall_step", fallen ? static_cast<double>(fall.status().step) : -1.0);
  m.set("first_fall_time", fallen ? fall.status().time : -1.0);
  // Without ground truth these are the estimate's (the planner's own view).
  m.set("median_landing_error_estimated", summary.median_landing_error_estimated);
  m.set("max_abs_ydot_estimated", summary.max_lateral_velocity);
  m.set("cadence", summary.cadence);
  m.set("wbdc_solved", static_cast<double>(controller.qpCounts().solved));
  m.set("wbdc_condensed", static_cast<double>(controller.qpCounts().condensed));
  m.set("wbdc_failures", static_cast<double>(controller.qpCounts().qp_failed + controller.qpCounts().bad_input +
                                             controller.qpCounts().singular_contact));
  // The control tick (estimator + controller) on this machine: on a robot it
  // must stay inside the control period.
  m.set("tick_median_us", median(tick_us.samples()));
  m.set("tick_p99_us", quantile(tick_us.samples(), 0.99));
  const LinkStats& ls = link.stats();
  m.set("link_lost", link_lost ? 1.0 : 0.0);
  m.set("link_lost_time", link_lost_time);
  m.set("link_packets_received", static_cast<double>(ls.received));
  m.set("link_packets_sent", static_cast<double>(ls.sent));
  m.set("link_packets_stale", static_cast<double>(ls.stale));
  m.set("link_packets_undecodable", static_cast<double>(ls.undecodable));
  m.set("link_packets_unacknowledged", static_cast<double>(ls.unacknowledged));
  m.set("link_packets_resent", static_cast<double>(ls.resent));
  m.set("link_send_failures", static_cast<double>(ls.send_failures));
  // The robot clock's reading at the first sensor packet: every time above counts from it.
  m.set("link_robot_time_origin", ls.time_origin);
  return m;
}

}  // namespace pab::runner
