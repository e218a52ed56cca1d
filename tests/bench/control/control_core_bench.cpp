// Per-tick cost of the control core on Mercury: the kinematics controller
// (Eq. 1-4) in double and single support, the swing-leg IK from the standing
// guess, the swing spline, the state machine, the safety layer and the
// low-level servos. No reference implementation of these exists to run beside
// them; MuJoCo's mass matrix (about 1.1 us, dependencies.md) is the scale.
// The stance IK's pseudo-inverse runs beside its JacobiSVD path on the same
// contact Jacobians (the ratio is the figure).

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include "control/kinematics_controller.hpp"
#include "control/leg_ik.hpp"
#include "control/low_level_controller.hpp"
#include "control/pseudo_inverse.hpp"
#include "control/safety.hpp"
#include "control/swing_trajectory.hpp"
#include "control/walking_state_machine.hpp"
#include "model/configuration.hpp"
#include "model/urdf_loader.hpp"

namespace {

using namespace pab;

const model::Model& mercury() {
  static const model::Model m = model::loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf");
  return m;
}

Eigen::VectorXd stance() {
  const model::Model& m = mercury();
  Eigen::VectorXd q = model::neutralConfiguration(m);
  q.head<3>() << 0.01, -0.02, 0.87;
  const Eigen::Quaterniond r(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(-0.01, Eigen::Vector3d::UnitX()));
  q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
  for (const char* s : {"r_", "l_"}) {
    q[m.configurationIndex(std::string(s) + "hip")] = -0.3;
    q[m.configurationIndex(std::string(s) + "knee")] = 0.6;
  }
  return q;
}

void BM_KinematicsController(benchmark::State& state) {
  control::KinematicsController kc(mercury(), control::mercuryBiped());
  const Eigen::VectorXd q = stance();
  const Eigen::Vector3d target(0.89, 0.0, 0.0);
  const std::array<bool, 2> contact = state.range(0) == 2 ? std::array<bool, 2>{true, true}
                                                          : std::array<bool, 2>{false, true};
  for (auto _ : state) {
    kc.solveStance(q, contact, target);
    benchmark::DoNotOptimize(kc.deltaQ().data());
  }
}
BENCHMARK(BM_KinematicsController)->Arg(2)->Arg(1)->ArgName("feet");

// Mercury's contact Jacobian at the stance configuration: one foot (3 x nv)
// or both (6 x nv), as the stance IK inverts it every tick.
Eigen::MatrixXd contactJacobian(int feet) {
  const model::Model& m = mercury();
  control::KinematicsController kc(m, control::mercuryBiped());
  const std::array<bool, 2> contact = feet == 2 ? std::array<bool, 2>{true, true} : std::array<bool, 2>{false, true};
  kc.solveStance(stance(), contact, Eigen::Vector3d(0.89, 0.0, 0.0));
  return kc.contactJacobian();
}

void BM_PseudoInverse(benchmark::State& state) {
  const Eigen::MatrixXd J = contactJacobian(static_cast<int>(state.range(0)));
  control::PseudoInverse pinv(static_cast<int>(J.rows()), static_cast<int>(J.cols()));
  for (auto _ : state) {
    pinv.compute(J, 1e-7);
    benchmark::DoNotOptimize(pinv.result().data());
  }
  state.counters["svd_path"] = pinv.lastUsedSvd() ? 1.0 : 0.0;
}
BENCHMARK(BM_PseudoInverse)->Arg(2)->Arg(1)->ArgName("feet");

// The reference: the same class's JacobiSVD path (what every matrix took
// before the Gram path), truncated at the same threshold.
void BM_JacobiSvdPseudoInverse(benchmark::State& state) {
  const Eigen::MatrixXd J = contactJacobian(static_cast<int>(state.range(0)));
  control::PseudoInverse pinv(static_cast<int>(J.rows()), static_cast<int>(J.cols()));
  for (auto _ : state) {
    pinv.computeBySvdOnly(J, 1e-7);
    benchmark::DoNotOptimize(pinv.result().data());
  }
}
BENCHMARK(BM_JacobiSvdPseudoInverse)->Arg(2)->Arg(1)->ArgName("feet");

void BM_LegIk(benchmark::State& state) {
  const model::Model& m = mercury();
  control::LegIk ik(m, control::mercuryBiped());
  const Eigen::VectorXd joints = stance().tail(m.nj);
  Eigen::VectorXd leg(3);
  const Eigen::Vector3d base(0.0, 0.0, 0.89), target(0.15, 0.25, 0.0);
  int iterations = 0;
  for (auto _ : state) {
    iterations = ik.solve(control::Side::Left, base, 0.0, target, joints, leg).iterations;
    benchmark::DoNotOptimize(leg.data());
  }
  state.counters["newton_iterations"] = iterations;
}
BENCHMARK(BM_LegIk);

void BM_SwingTrajectoryEvaluate(benchmark::State& state) {
  control::SwingJointTrajectory traj(3);
  traj.plan(Eigen::Vector3d(0.05, -0.4, 0.6), Eigen::Vector3d(0.02, -0.75, 1.4), Eigen::Vector3d(-0.04, -0.1, 0.45), 0.33);
  traj.replan(0.2, Eigen::Vector3d(0.0, -0.2, 0.5));
  Eigen::VectorXd q(3), qd(3), qdd(3);
  double t = 0.0;
  for (auto _ : state) {
    traj.evaluate(t, q, qd, qdd);
    t = t > 0.33 ? 0.0 : t + 1.0 / 1500.0;
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_SwingTrajectoryEvaluate);

void BM_StateMachine(benchmark::State& state) {
  control::WalkingStateMachine sm;
  control::StateMachineInput in;
  for (auto _ : state) {
    in.time += 1.0 / 1500.0;
    benchmark::DoNotOptimize(sm.update(in).phase);
  }
}
BENCHMARK(BM_StateMachine);

void BM_SafetyAndServos(benchmark::State& state) {
  control::SafetyLayer safety(control::mercuryJointLimits());
  control::LowLevelController servos(std::vector<control::JointServoParams>(6));
  Eigen::VectorXd q(6), qd(6), tau(6), current(6);
  q << 0.1, -0.3, 0.8, -0.1, -0.3, 0.8;
  qd.setConstant(0.1);
  tau.setConstant(5.0);
  const Eigen::VectorXd motor = 102.92 * q;
  for (auto _ : state) {
    const control::CheckedJointCommand& c = safety.filter(q, qd, tau, true, q, qd);
    servos.update(c.q(), c.qdot(), c.tau(), motor, motor, current);
    benchmark::DoNotOptimize(current.data());
  }
}
BENCHMARK(BM_SafetyAndServos);

}  // namespace

BENCHMARK_MAIN();
