// Goldfarb-Idnani solve time on Mercury-WBDC-shaped problems (15 variables,
// 6 equalities, 6 inequalities in single support; 18, 6, 12 in double).
// No reference QP library is in the registry that solves these at control
// rates (dependencies.md: ALGLIB ~234 us); the goal is a median <= 10 us.

#include <benchmark/benchmark.h>

#include "bench/qp/wbdc_shaped_problems.hpp"
#include "qp/goldfarb_idnani.hpp"

namespace {

void solve_wbdc_shaped(benchmark::State& state) {
  const int contacts = static_cast<int>(state.range(0));
  const pab::qp::bench::DenseQp qp = pab::qp::bench::wbdc_shaped_problem(contacts, static_cast<double>(state.range(1)));
  pab::qp::GoldfarbIdnaniSolver solver({18, 6, 12});
  int iterations = 0;
  for (auto _ : state) {
    const pab::qp::Result r = solver.solve(qp.G, qp.g, qp.CE, qp.ce, qp.CI, qp.ci);
    if (!r.optimal()) state.SkipWithError("not optimal");
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.solution);
  }
  state.counters["active_set_iterations"] = iterations;
}
// {contacts, normal-force bound of the last foot in N}: single support,
// double support, and mid-transition with the lifting foot's bound at 10 N.
BENCHMARK(solve_wbdc_shaped)
    ->ArgNames({"contacts", "last_bound_N"})
    ->Args({1, 200})
    ->Args({2, 200})
    ->Args({2, 10});

}  // namespace

BENCHMARK_MAIN();
