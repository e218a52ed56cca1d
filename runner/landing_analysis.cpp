#include "landing_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "backends/sim_seed_stats.hpp"
#include "common/input_error.hpp"
#include "common/no_data.hpp"
#include "markdown_table.hpp"

namespace pab::runner {

namespace {

struct StepSample {
  double step = 0.0;  // [m] planned lateral step
  double swing_time = 0.0, landed = 0.0, command = 0.0, tracking = 0.0, command_height = 0.0;
};

}  // namespace

LandingAnalysis analyzeLandings(const TraceTable& log, const TraceTable& trace, const LandingAnalysisOptions& o,
                                const std::string& log_source, const std::string& trace_source) {
  // The edges are the command line's (--edges), not the log's.
  for (std::size_t i = 0; i < o.edges.size(); ++i)
    if (!std::isfinite(o.edges[i]) || (i > 0 && o.edges[i] <= o.edges[i - 1])) {
      std::string given;
      for (const double edge : o.edges) given += (given.empty() ? "" : ",") + metricText(edge);
      throw InputError({"--edges", 0, 0}, "bin edges must be finite and increasing, got " + given);
    }
  const std::size_t l_seed = log.column("seed", log_source), l_step = log.column("step", log_source),
                    l_t = log.column("t", log_source), l_swing = log.column("swing", log_source),
                    l_planned = log.column("planned_y", log_source), l_foot = log.column("foot_y", log_source);
  const std::size_t t_seed = trace.column("seed", trace_source), t_t = trace.column("t", trace_source),
                    t_phase = trace.column("phase", trace_source);
  const std::size_t foot_y[2] = {trace.column("right_foot_y", trace_source), trace.column("left_foot_y", trace_source)};
  const std::size_t foot_z[2] = {trace.column("right_foot_z", trace_source), trace.column("left_foot_z", trace_source)};
  const std::size_t cmd_y[2] = {trace.column("cmd_right_foot_y", trace_source),
                                trace.column("cmd_left_foot_y", trace_source)};
  const std::size_t cmd_z[2] = {trace.column("cmd_right_foot_z", trace_source),
                                trace.column("cmd_left_foot_z", trace_source)};

  // Both files are in (seed, time) order: one cursor walks the trace.
  const auto before_row = [&](const std::vector<double>& r, double seed, double t) {
    return r[t_seed] < seed || (r[t_seed] == seed && r[t_t] <= t);
  };
  std::vector<StepSample> samples;
  std::size_t cursor = 0;
  for (std::size_t i = 1; i < log.rows.size(); ++i) {
    const std::vector<double>& row = log.rows[i];
    const std::vector<double>& before = log.rows[i - 1];
    if (before[l_seed] != row[l_seed] || row[l_step] <= o.skip_steps) continue;
    const int side = row[l_swing] > 0.5 ? 1 : 0;  // control::index: 0 right, 1 left
    const double target = row[l_planned], stance = before[l_foot];
    const double outward = target >= stance ? 1.0 : -1.0;
    // The swing's single-support rows: after the previous touch-down, up to this one.
    while (cursor < trace.rows.size() && before_row(trace.rows[cursor], row[l_seed], before[l_t])) ++cursor;
    std::size_t first = trace.rows.size(), last = trace.rows.size();
    for (; cursor < trace.rows.size() && before_row(trace.rows[cursor], row[l_seed], row[l_t]); ++cursor) {
      if (trace.rows[cursor][t_phase] != o.swing_phase) continue;
      if (first == trace.rows.size()) first = cursor;
      last = cursor;
    }
    if (first == trace.rows.size()) continue;  // this seed or step was not traced
    const std::vector<double>& td = trace.rows[last];
    StepSample s;
    s.step = std::abs(target - stance);
    s.swing_time = td[t_t] - trace.rows[first][t_t];
    s.landed = (row[l_foot] - target) * outward;
    s.command = (td[cmd_y[side]] - target) * outward;
    s.tracking = (td[foot_y[side]] - td[cmd_y[side]]) * outward;
    s.command_height = td[cmd_z[side]] - td[foot_z[side]];
    samples.push_back(s);
  }
  if (samples.empty())
    throw InputError({trace_source, 0, 0},
                     "no step to analyse: log.csv has " + std::to_string(log.rows.size()) +
                         " steps, and a step counts after the first " + std::to_string(o.skip_steps) +
                         " (--skip) when the step before it gives its stance foot and trace.csv holds its swing");

  LandingAnalysis out;
  out.steps = static_cast<int>(samples.size());
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b <= o.edges.size(); ++b) {
    LandingBin bin;
    bin.low = b == 0 ? 0.0 : o.edges[b - 1];
    bin.high = b == o.edges.size() ? inf : o.edges[b];
    std::vector<double> swing, landed, command, tracking, height;
    for (const StepSample& s : samples) {
      if (s.step < bin.low || s.step >= bin.high) continue;
      swing.push_back(s.swing_time);
      landed.push_back(s.landed);
      command.push_back(s.command);
      tracking.push_back(s.tracking);
      height.push_back(s.command_height);
    }
    bin.steps = static_cast<int>(swing.size());
    bin.swing_time = median(std::move(swing));
    bin.landed = median(std::move(landed));
    bin.command = median(std::move(command));
    bin.tracking = median(std::move(tracking));
    bin.command_height = median(std::move(height));
    out.bins.push_back(bin);
  }
  return out;
}

}  // namespace pab::runner
