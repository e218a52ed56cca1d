// Stage 1: the robot hung (base welded to the world, feet in the air). Both
// legs follow the paper's swing joint trajectory (sinusoidal spline through
// start, retract and landing configurations) through the SEAs, driven by the
// low-level servo (PD on the motor encoder + feed-forward current, Sec. III-C).
// The feed-forward is inverse dynamics of the desired motion (RNEA, base at
// rest). Checks: tracking error small with the feed-forward and clearly
// smaller than with PD alone (the paper's claim that the feed-forward improves
// tracking, Sec. III-C).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "closed_loop_harness.hpp"
#include "control/swing_trajectory.hpp"
#include "model/rnea.hpp"

namespace pab::test {
namespace {

struct TrackingResult {
  double rms_error = 0.0;  // rad, over all joints and ticks of the swings
  double max_error = 0.0;  // rad
};

TrackingResult track(bool feed_forward) {
  runner::SimBackendParams sim = mercurySimParams();
  sim.sim.world.fixed_base = true;
  sim.spring.enabled = false;
  runner::SimBackend backend(mercuryUrdf(), sim);
  const model::Model model = mercuryControllerModel(sim.sim.actuators);
  model::Data data(model);

  // Hang at the walking posture's joints, 1.2 m up (feet clear of the ground).
  const control::WalkingControllerParams params = control::mercuryWalkingControllerParams();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nq);
  q0[3] = 1.0;
  q0[2] = 1.2;
  q0.tail(6) << 0.0, -0.45, 0.9, 0.0, -0.45, 0.9;  // rad, a bent standing leg (chosen)
  backend.place(model, q0);

  // Each leg: start -> retract (hip -0.3, knee +0.6 rad more, the abduction
  // out by 0.1 rad) -> landing (hip forward 0.2 rad): swing-sized motions.
  const double T = params.state_machine.walk.swing_duration;  // 0.33 s [paper Table I]
  control::SwingJointTrajectory traj(6);
  Eigen::VectorXd start = q0.tail(6), mid = start, end = start;
  mid += (Eigen::VectorXd(6) << -0.1, -0.3, 0.6, 0.1, -0.3, 0.6).finished();
  end += (Eigen::VectorXd(6) << -0.05, -0.2, 0.1, 0.05, -0.2, 0.1).finished();

  SensorData sensors = backend.makeSensorData();
  JointCommand command;
  command.resize(6);
  Eigen::VectorXd q(6), qd(6), qdd(6), qm(model.nq), vm(model.nv), am(model.nv);
  TrackingResult out;
  long samples = 0;
  const double settle = 0.5;  // s at the start posture before the first swing
  const int swings = 4;       // back and forth
  const double dt = backend.timeStep();
  int planned_swing = -1;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (t > settle + swings * T) break;
    const int swing = t < settle ? -1 : static_cast<int>((t - settle) / T);
    const double ts = swing < 0 ? 0.0 : t - settle - swing * T;
    if (swing >= 0 && swing != planned_swing) {
      planned_swing = swing;
      if (swing % 2 == 0) traj.plan(start, mid, end, T);
      else traj.plan(end, mid, start, T);
    }
    if (swing < 0) {
      q = start;
      qd.setZero();
      qdd.setZero();
    } else {
      traj.evaluate(ts, q, qd, qdd);
    }
    backend.read(sensors);
    command.q_desired = q;
    command.qdot_desired = qd;
    command.tau_feedforward.setZero();
    if (feed_forward) {
      qm = q0;
      qm.tail(6) = q;
      vm.setZero();
      vm.tail(6) = qd;
      am.setZero();
      am.tail(6) = qdd;
      command.tau_feedforward = model::rnea(model, data, qm, vm, am).tail(6);
    }
    backend.write(command);
    if (swing >= 0) {
      const Eigen::VectorXd e = backend.simTruth().q.tail(6) - q;
      out.rms_error += e.squaredNorm();
      out.max_error = std::max(out.max_error, e.cwiseAbs().maxCoeff());
      samples += 6;
    }
    backend.advance();
  }
  out.rms_error = std::sqrt(out.rms_error / static_cast<double>(samples));
  return out;
}

TEST(ClosedLoopHung, SwingTrajectoryTrackedThroughSeasWithFeedForward) {
  const TrackingResult with_ff = track(true);
  const TrackingResult pd_only = track(false);
  std::cout << "hung: rms error with feed-forward " << with_ff.rms_error << " rad (max " << with_ff.max_error
            << "), PD only " << pd_only.rms_error << " rad (max " << pd_only.max_error << ")\n";
  // A swing moves the joints by up to 0.6 rad in 0.165 s. Bound chosen:
  // 0.01 rad at the hip is 9 mm at the foot, inside the paper's 0.015 m
  // landing budget (measured: 0.0042 rad with, 0.025 rad without feed-forward).
  EXPECT_LT(with_ff.rms_error, 0.01);
  EXPECT_LT(with_ff.max_error, 0.03);
  EXPECT_LT(with_ff.rms_error, 0.5 * pd_only.rms_error) << "the feed-forward current must improve tracking";
}

}  // namespace
}  // namespace pab::test
