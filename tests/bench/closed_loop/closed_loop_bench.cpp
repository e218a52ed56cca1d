// Speed of Mercury's closed loop (the benchmark): the ODE simulator
// stepped by the full control tick, 10 s of stepping in place after the
// release (the 4.5 s start-up runs first, untimed), per estimator.
//
// Each repetition reports, all from the same 15,000 ticks so the ratios hold:
//   real_time_factor  simulated s / wall s of the whole loop (read, tick,
//                     write, servo + simulator step); goal >= 30 on one core
//   tick_median_us, tick_p99_us   the control tick, WalkingController::update
//                     (estimator, state machine, planner, kinematics
//                     controller, swing IK, WBDC, safety), timed one by one
//   sim_median_us, sim_p99_us     SimBackend::advance alone (low-level servo,
//                     virtual spring, ODE step, sensors, ground truth)
// The Time column is the wall time of the 10 s of simulated stepping.
//
//   closed_loop_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "closed_loop_harness.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using pab::estimation::EstimatorMode;

constexpr double kStepping = 10.0;  // s of simulated stepping timed after the release (issue: e.g. 10 s)

double microseconds(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

// q-quantile (0..1) of `values` by nth_element (reorders them).
double quantile(std::vector<double>& values, double q) {
  const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[static_cast<std::size_t>(k)];
}

void runClosedLoop(benchmark::State& state, EstimatorMode mode) {
  const pab::control::WalkingControllerParams params = pab::control::mercuryWalkingControllerParams();
  std::vector<double> tick_us, sim_us;
  for (auto _ : state) {
    pab::test::ClosedLoop loop(params, pab::test::mercurySimParams(), mode);
    const pab::test::LoopResult startup = loop.run(params.state_machine.startup.release_time, 0);
    if (startup.fall.fallen) {
      state.SkipWithError("fell during the start-up");
      return;
    }
    auto& backend = loop.backend();
    auto& controller = loop.controller();
    const auto ticks = static_cast<std::size_t>(kStepping / backend.timeStep() + 0.5);
    tick_us.assign(ticks, 0.0);
    sim_us.assign(ticks, 0.0);
    pab::control::FallDetector fall;
    const Clock::time_point start = Clock::now();
    for (std::size_t k = 0; k < ticks; ++k) {
      backend.read(loop.sensors());
      const Clock::time_point t0 = Clock::now();
      const pab::JointCommand& command = controller.update(loop.sensors());
      const Clock::time_point t1 = Clock::now();
      backend.write(command);
      backend.advance();
      const Clock::time_point t2 = Clock::now();
      tick_us[k] = microseconds(t1 - t0);
      sim_us[k] = microseconds(t2 - t1);
      if (fall.check(backend.simTruth().q, backend.simulator().time(), controller.phase().steps)) {
        state.SkipWithError("fell while stepping");
        return;
      }
    }
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    state.SetIterationTime(wall);
    state.counters["real_time_factor"] = kStepping / wall;
    state.counters["steps"] = static_cast<double>(controller.phase().steps - startup.steps);
  }
  state.counters["tick_median_us"] = quantile(tick_us, 0.5);
  state.counters["tick_p99_us"] = quantile(tick_us, 0.99);
  state.counters["sim_median_us"] = quantile(sim_us, 0.5);
  state.counters["sim_p99_us"] = quantile(sim_us, 0.99);
}

void BM_ClosedLoop_Oracle(benchmark::State& state) { runClosedLoop(state, EstimatorMode::Oracle); }
void BM_ClosedLoop_Mocap(benchmark::State& state) { runClosedLoop(state, EstimatorMode::Mocap); }

BENCHMARK(BM_ClosedLoop_Oracle)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoop_Mocap)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
