// 1,000 LIP steps x 100 seeds (the budget: under a second), with the
// planner's matrix step map (lib/planner/step_map) on the same errors as the
// reference in the same binary.
#include <benchmark/benchmark.h>

#include "backends/lip_backend.hpp"
#include "experiment_loader.hpp"
#include "planner/step_map.hpp"

namespace {

using namespace pab::runner;

const Experiment& case1() {
  static const Experiment e = resolveExperiment("lip-case1", {"steps=1000", "seeds=100", "lip.step_limit=5"}).config;
  return e;
}

// The LIP backend's inner loop: closed-form LIP + Eq. 16 planner, both axes.
void BM_LipBackend_1000Steps_100Seeds(benchmark::State& state) {
  const LipSimulation sim = lipSimulation(case1());
  for (auto _ : state) {
    int steps = 0;
    for (std::uint64_t seed = 1; seed <= 100; ++seed)
      steps += simulateLipSeed(sim, seed, [](const LipStepRecord&) { return true; }).steps_completed;
    benchmark::DoNotOptimize(steps);
  }
  state.SetItemsProcessed(state.iterations() * 100 * 1000);
}
BENCHMARK(BM_LipBackend_1000Steps_100Seeds)->Unit(benchmark::kMillisecond);

// The whole `run` of the backend (metrics and the uncertainty analysis, no log rows).
void BM_LipBackendRun_1000Steps_100Seeds(benchmark::State& state) {
  Experiment e = case1();
  e.log.seeds = 0;
  struct Null : LogSink {
    void row(std::span<const double>) override {}
  } sink;
  for (auto _ : state) {
    LipBackend backend(e);
    benchmark::DoNotOptimize(backend.run(sink, {}));
  }
}
BENCHMARK(BM_LipBackendRun_1000Steps_100Seeds)->Unit(benchmark::kMillisecond);

// Reference: Eq. 19 in matrix form (planner::stepWithErrors), same draws, both axes.
void BM_StepMapReference_1000Steps_100Seeds(benchmark::State& state) {
  const Experiment& e = case1();
  pab::planner::StepMap maps[2];
  for (int axis = 0; axis < 2; ++axis)
    maps[axis] = pab::planner::makeStepMap({e.planner.omega(), e.planner.t_prime[axis], e.planner.kappa[axis],
                                            e.lip.step_period});
  for (auto _ : state) {
    double sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      SeededErrors errors(seed, e.noise);
      Eigen::Vector2d x[2] = {{e.lip.initial_position.x(), e.lip.initial_velocity.x()},
                              {e.lip.initial_position.y(), e.lip.initial_velocity.y()}};
      for (int k = 0; k < 1000; ++k)
        for (int axis = 0; axis < 2; ++axis) {
          const Eigen::Vector2d d = errors.delta();
          x[axis] = pab::planner::stepWithErrors(maps[axis], x[axis], d, errors.eta());
        }
      sum += x[0][0] + x[1][0];
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 100 * 1000);
}
BENCHMARK(BM_StepMapReference_1000Steps_100Seeds)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
