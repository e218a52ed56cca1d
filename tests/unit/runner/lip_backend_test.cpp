// The LIP step backend against the planner's step map written another way
// (matrix form of Eq. 19, lib/planner/step_map), and its error draws.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "backends/lip_backend.hpp"
#include "common/input_error.hpp"
#include "experiment_loader.hpp"
#include "planner/step_map.hpp"

namespace {

using namespace pab::runner;

LipSimulation simulationOf(const std::vector<std::string>& overrides) {
  return lipSimulation(resolveExperiment("lip-case2", overrides).config);
}

// Each axis of the closed-form simulation equals x_{k+1} = A x + B (K (x + delta) + eta)
// with the same errors, for the axis' own t' and kappa.
TEST(LipBackend, MatchesTheStepMapWithTheSameErrors) {
  const LipSimulation sim = simulationOf({"steps=60", "noise.delta_max=0.01", "noise.eta_max=0.02",
                                          "lip.initial_velocity=[0.2,-0.1]", "planner.target=[0.3,-0.1]"});
  std::vector<LipStepRecord> records;
  simulateLipSeed(sim, 7, [&](const LipStepRecord& r) {
    records.push_back(r);
    return true;
  });
  ASSERT_EQ(records.size(), 60u);
  for (int axis = 0; axis < 2; ++axis) {
    pab::planner::StepMapParams params;
    params.omega = sim.planner.omega();
    params.t_prime = sim.planner.t_prime[axis];
    params.kappa = sim.planner.kappa[axis];
    params.step_period = sim.lip.step_period;
    const auto map = pab::planner::makeStepMap(params);
    const double target = sim.planner.target[axis];
    Eigen::Vector2d x(records[0].state.position[axis] - target, records[0].state.velocity[axis]);
    for (std::size_t k = 0; k + 1 < records.size(); ++k) {
      const Eigen::Vector2d delta(records[k].delta_position[axis], records[k].delta_velocity[axis]);
      x = pab::planner::stepWithErrors(map, x, delta, records[k].eta[axis]);
      EXPECT_NEAR(x[0], records[k + 1].state.position[axis] - target, 1e-12) << "axis " << axis << " step " << k;
      EXPECT_NEAR(x[1], records[k + 1].state.velocity[axis], 1e-12) << "axis " << axis << " step " << k;
    }
  }
}

// Without errors the lateral state contracts by the step map's spectral
// radius: after 2n steps |x| shrinks at least like rho^(2n) up to the
// eigenvector conditioning, and every step is feasible.
TEST(LipBackend, ErrorFreeRunConvergesAtTheSpectralRate) {
  const LipSimulation sim = simulationOf({"steps=40", "noise.delta_max=0", "noise.eta_max=0",
                                          "lip.initial_position=[0.05,0.05]"});
  double first = 0.0, last = 0.0;
  const auto outcome = simulateLipSeed(sim, 1, [&](const LipStepRecord& r) {
    const double n = std::hypot(r.state.position.y(), r.state.velocity.y());
    if (r.index == 0) first = n;
    last = n;
    return true;
  });
  EXPECT_TRUE(outcome.survived);
  EXPECT_EQ(outcome.steps_completed, 40);
  pab::planner::StepMapParams params{sim.planner.omega(), sim.planner.t_prime.y(), sim.planner.kappa.y(),
                                     sim.lip.step_period};
  const auto map = pab::planner::makeStepMap(params);
  const double rho = map.A_c.eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_LT(last, first * std::pow(rho, 39) * 10.0);
  EXPECT_GT(last, first * std::pow(rho, 39) * 0.01);  // not faster than the slowest mode either
}

TEST(LipBackend, AStepBeyondTheLimitEndsTheSeed) {
  // A 1 m/s lateral push needs a step far beyond 0.1 m.
  const LipSimulation sim = simulationOf({"steps=10", "noise.eta_max=0", "noise.delta_max=0",
                                          "lip.step_limit=0.1", "lip.initial_position=[0,0]",
                                          "lip.initial_velocity=[0,1]"});
  int rows = 0;
  bool fell = false;
  const auto outcome = simulateLipSeed(sim, 1, [&](const LipStepRecord& r) {
    ++rows;
    fell = r.fell;
    // Eq. 16 by hand for the first step: p - x = kappa (x - target) + coth(w t')/w xdot.
    const double w = sim.planner.omega();
    EXPECT_NEAR(r.step.y(), 1.0 / std::tanh(w * 0.18) / w * 1.0, 1e-12);
    return true;
  });
  EXPECT_EQ(rows, 1);
  EXPECT_TRUE(fell);
  EXPECT_FALSE(outcome.survived);
  EXPECT_EQ(outcome.steps_completed, 0);
}

TEST(SeededErrors, StayWithinTheBoundsAndRepeatPerSeed) {
  NoiseConfig noise{0.03, 0.045, ErrorDistribution::uniform};
  SeededErrors a(5, noise), b(5, noise), c(6, noise);
  double max_delta = 0.0, max_eta = 0.0, mean_eta = 0.0;
  bool differs = false;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d d = a.delta();
    const double e = a.eta();
    EXPECT_EQ(d, b.delta());
    EXPECT_EQ(e, b.eta());
    differs = differs || c.delta() != d;
    c.eta();
    max_delta = std::max(max_delta, d.norm());
    max_eta = std::max(max_eta, std::abs(e));
    mean_eta += e / n;
  }
  EXPECT_TRUE(differs);
  EXPECT_LE(max_delta, 0.03);
  EXPECT_GT(max_delta, 0.0299);  // uniform in the disc reaches the rim
  EXPECT_LE(max_eta, 0.045);
  EXPECT_NEAR(mean_eta, 0.0, 4.0 * 0.045 / std::sqrt(3.0 * n));  // 4 sigma of the mean
  SeededErrors x(1, {0.03, 0.045, ErrorDistribution::extreme});
  for (int i = 0; i < 100; ++i) {
    EXPECT_NEAR(x.delta().norm(), 0.03, 1e-15);
    EXPECT_EQ(std::abs(x.eta()), 0.045);
  }
}

TEST(LipBackend, MetricsReportTheWorstSeedAndTheAnalysis) {
  auto e = resolveExperiment("lip-case1", {"seeds=20", "steps=300"}).config;
  LipBackend backend(e);
  struct Rows : pab::runner::LogSink {
    int n = 0;
    void row(std::span<const double> v) override {
      EXPECT_EQ(v.size(), 18u);
      ++n;
    }
  } rows;
  const Metrics m = backend.run(rows, {});
  // log.seeds = 1: the first seed's rows only; compare with a direct run.
  const auto first = simulateLipSeed(lipSimulation(e), e.seed, [](const LipStepRecord&) { return true; });
  EXPECT_EQ(rows.n, first.steps_completed + (first.survived ? 0 : 1));
  // The worst seed: every seed run directly, the min and max taken here.
  long min_steps = first.steps_completed;
  double max_ydot = first.max_abs_velocity.y();
  for (int k = 1; k < 20; ++k) {
    const auto seed = simulateLipSeed(lipSimulation(e), e.seed + static_cast<std::uint64_t>(k),
                                      [](const LipStepRecord&) { return true; });
    min_steps = std::min<long>(min_steps, seed.steps_completed);
    max_ydot = std::max(max_ydot, seed.max_abs_velocity.y());
  }
  EXPECT_EQ(*m.find("min_steps_completed"), static_cast<double>(min_steps));
  EXPECT_EQ(*m.find("max_abs_ydot"), max_ydot);
  EXPECT_LE(*m.find("max_step"), e.lip.step_limit);
  EXPECT_EQ(*m.find("seeds_run"), 20.0);
  EXPECT_EQ(*m.find("analysis_ball_inside_feasible"), 0.0);
}

// The per-seed statistics, recomputed from every seed's log rows: each seed's
// largest |ydot| over the switches after lip.skip_steps (the failing one
// excluded), their 10/50/90 % nearest-rank quantiles, and the median of the
// seeds' typical four-step windows.
TEST(LipBackend, PerSeedStatisticsFollowFromTheLog) {
  auto e = resolveExperiment("lip-case2-run", {"seeds=40", "steps=60", "lip.skip_steps=7", "log.seeds=40",
                                               "noise.eta_max=0.05"})
               .config;
  LipBackend backend(e);
  struct Rows : pab::runner::LogSink {
    std::map<double, std::vector<double>> abs_ydot;  // seed -> |ydot| of the counted switches
    void row(std::span<const double> v) override {
      if (v[1] >= 7 && v[17] == 0.0) abs_ydot[v[0]].push_back(std::abs(v[6]));
    }
  } rows;
  const Metrics m = backend.run(rows, {});
  ASSERT_EQ(rows.abs_ydot.size(), 40u);
  std::vector<double> maxima, windows;
  double worst = 0.0;
  for (const auto& [seed, v] : rows.abs_ydot) {
    maxima.push_back(*std::max_element(v.begin(), v.end()));
    worst = std::max(worst, maxima.back());
    std::vector<double> peaks;
    for (std::size_t i = 0; i + 4 <= v.size(); ++i) peaks.push_back(std::max({v[i], v[i + 1], v[i + 2], v[i + 3]}));
    std::sort(peaks.begin(), peaks.end());
    const std::size_t h = peaks.size() / 2;
    windows.push_back(peaks.size() % 2 ? peaks[h] : 0.5 * (peaks[h - 1] + peaks[h]));
  }
  std::sort(maxima.begin(), maxima.end());
  std::sort(windows.begin(), windows.end());
  EXPECT_DOUBLE_EQ(*m.find("max_abs_ydot"), worst);
  EXPECT_DOUBLE_EQ(*m.find("p10_seed_max_abs_ydot"), maxima[3]);   // rank ceil(0.1 * 40) = 4
  EXPECT_DOUBLE_EQ(*m.find("median_seed_max_abs_ydot"), 0.5 * (maxima[19] + maxima[20]));  // 40 seeds
  EXPECT_DOUBLE_EQ(*m.find("p90_seed_max_abs_ydot"), maxima[35]);
  EXPECT_DOUBLE_EQ(*m.find("median_seed_typical_window_abs_ydot"), 0.5 * (windows[19] + windows[20]));
  // Leaving out the start changes what the maxima are over.
  auto from_start = e;
  from_start.lip.skip_steps = 0;
  const auto all = simulateLipSeed(lipSimulation(from_start), e.seed, [](const LipStepRecord&) { return true; });
  const auto later = simulateLipSeed(lipSimulation(e), e.seed, [](const LipStepRecord&) { return true; });
  EXPECT_EQ(all.steps_counted - later.steps_counted, 7);
  EXPECT_GE(all.max_abs_velocity.y(), later.max_abs_velocity.y());
}

// Backend lip cannot check a closed-loop claim: an input error at the key,
// before anything runs.
TEST(LipBackend, RejectsClosedLoopExpectations) {
  try {
    (void)resolveExperiment("lip-case2", {"expect.max_median_landing_error=0.01"});
    FAIL() << "accepted";
  } catch (const pab::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("backend lip cannot check expect.max_median_landing_error"),
              std::string::npos)
        << err.what();
    EXPECT_EQ(err.where().file, "--set expect.max_median_landing_error=0.01");
  }
  EXPECT_NO_THROW((void)resolveExperiment("lip-case2", {"expect.max_lateral_position=0.2"}));
}

}  // namespace
