// WBDC on Mercury: the QP alone on problems recorded from the real controller
// (single support, double support, mid-transition), and the whole step
// (dynamics, contact Jacobians, projector, QP, torque), by the condensed QP
// in F (the default) and by the full QP in [F; rho] (the reference path,
// Wbdc::force_full_qp), in the same run. Goals: QP median
// <= 10 us, step <= 25 us. No reference WBDC exists to run beside it; the
// MuJoCo mass matrix + bias forces (about 1.4 us, dependencies.md) bound what
// the dynamics part of a step can cost.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "control/wbdc.hpp"
#include "model/configuration.hpp"
#include "model/urdf_loader.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct MercuryWbdc {
  pab::model::Model model;
  std::vector<pab::control::WbdcContact> single, both, transition;
  VectorXd q, v, q_d, v_d, a_d;

  MercuryWbdc() {
    pab::model::ModelOptions options;
    options.jointOrder = {"r_abduction", "r_hip", "r_knee", "l_abduction", "l_hip", "l_knee"};
    model = pab::model::loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf", options);
    const int right = model.frameIndex("r_foot"), left = model.frameIndex("l_foot");
    using pab::control::ContactType;
    single = {{right, ContactType::kPoint, 200.0}};
    both = {{right, ContactType::kPoint, 200.0}, {left, ContactType::kPoint, 200.0}};
    transition = {{right, ContactType::kPoint, 200.0}, {left, ContactType::kPoint, 10.0}};
    // A walking-like state: knees bent, some velocity and tracking error.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    q = pab::model::neutralConfiguration(model);
    q[2] = 0.85;
    const double joints[6] = {-0.03, -0.35, 0.7, 0.03, -0.35, 0.7};
    for (int j = 0; j < 6; ++j) q[7 + j] = joints[j];
    v = VectorXd::NullaryExpr(model.nv, [&] { return 0.3 * u(rng); });
    q_d = q;
    for (int j = 0; j < 6; ++j) q_d[7 + j] += 0.02 * u(rng);
    v_d = VectorXd::Zero(model.nv);
    a_d = VectorXd::Zero(model.nv);
  }

  const std::vector<pab::control::WbdcContact>& contacts(int which) const {
    return which == 0 ? single : which == 1 ? both : transition;
  }
  static pab::control::WbdcParams params() {
    pab::control::WbdcParams p;
    p.kp = VectorXd::Constant(6, 300.0);  // facts: stance Kp 300
    p.kd = VectorXd::Constant(6, 10.0);   // facts: Kd 5-15
    return p;
  }
};

const char* kCaseNames[] = {"single_support", "double_support", "transition_10N"};

void wbdc_qp_recorded(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const MercuryWbdc m;
  pab::control::Wbdc wbdc(m.model, MercuryWbdc::params(), 2);
  if (!wbdc.step({m.q, m.v, m.q_d, m.v_d, m.a_d, m.contacts(which)}).ok()) {
    state.SkipWithError("WBDC step failed");
    return;
  }
  const auto view = wbdc.last_qp();  // record the problem
  const MatrixXd G = view.G, CE = view.CE, CI = view.CI;
  const VectorXd g = view.g, ce = view.ce, ci = view.ci;
  pab::qp::GoldfarbIdnaniSolver solver({24, 6, 36});
  int iterations = 0;
  for (auto _ : state) {
    const pab::qp::Result r = solver.solve(G, g, CE, ce, CI, ci);
    if (!r.optimal()) state.SkipWithError("not optimal");
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.solution);
  }
  state.SetLabel(kCaseNames[which]);
  state.counters["variables"] = static_cast<double>(G.rows());
  state.counters["inequalities"] = static_cast<double>(CI.rows());
  state.counters["active_set_iterations"] = iterations;
}
BENCHMARK(wbdc_qp_recorded)->DenseRange(0, 2);

void run_step(benchmark::State& state, bool full_qp) {
  const int which = static_cast<int>(state.range(0));
  const MercuryWbdc m;
  pab::control::Wbdc wbdc(m.model, MercuryWbdc::params(), 2);
  wbdc.force_full_qp(full_qp);
  const pab::control::WbdcInput input{m.q, m.v, m.q_d, m.v_d, m.a_d, m.contacts(which)};
  for (auto _ : state) {
    const pab::control::WbdcResult r = wbdc.step(input);
    if (!r.ok()) state.SkipWithError("WBDC step failed");
    benchmark::DoNotOptimize(r.solution);
  }
  const pab::control::WbdcQpPath expected =
      full_qp ? pab::control::WbdcQpPath::kFull : pab::control::WbdcQpPath::kCondensed;
  if (wbdc.last_path() != expected) state.SkipWithError("unexpected QP path");
  state.SetLabel(kCaseNames[which]);
}

void wbdc_step(benchmark::State& state) { run_step(state, false); }
BENCHMARK(wbdc_step)->DenseRange(0, 2);

void wbdc_step_full_qp(benchmark::State& state) { run_step(state, true); }
BENCHMARK(wbdc_step_full_qp)->DenseRange(0, 2);

}  // namespace

BENCHMARK_MAIN();
