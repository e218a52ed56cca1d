#include "landing_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "backends/landing_error_columns.hpp"
#include "backends/sim_seed_stats.hpp"
#include "common/input_error.hpp"
#include "common/no_data.hpp"
#include "markdown_table.hpp"

namespace pab::runner {

namespace {

constexpr int kParts = static_cast<int>(kLateralErrorPartNames.size());  // the log's y_error_ columns


struct StepSample {
  double step = 0.0;  // [m] planned lateral step
  double swing_time = 0.0, landed = 0.0, command = 0.0, tracking = 0.0, command_height = 0.0;
  double parts[kParts] = {};  // + outward, as landed (NaN where the log has no such column)
};

// The trace's quantities for the step ending at log row `row` (whose stance
// foot the row before gives); false when the trace has no swing for it.
class TraceCursor {
 public:
  TraceCursor(const TraceTable& trace, const LandingAnalysisOptions& o, const std::string& source)
      : trace_(trace), o_(o), t_seed_(trace.column("seed", source)), t_t_(trace.column("t", source)),
        t_phase_(trace.column("phase", source)),
        foot_y_{trace.column("right_foot_y", source), trace.column("left_foot_y", source)},
        foot_z_{trace.column("right_foot_z", source), trace.column("left_foot_z", source)},
        cmd_y_{trace.column("cmd_right_foot_y", source), trace.column("cmd_left_foot_y", source)},
        cmd_z_{trace.column("cmd_right_foot_z", source), trace.column("cmd_left_foot_z", source)} {}

  bool sample(double seed, double previous_touchdown, double touchdown, int side, double target, double outward,
              StepSample& s) {
    // Both files are in (seed, time) order: one cursor walks the trace.
    const auto before_row = [&](const std::vector<double>& r, double t) {
      return r[t_seed_] < seed || (r[t_seed_] == seed && r[t_t_] <= t);
    };
    const std::size_t end = trace_.rows.size();
    while (cursor_ < end && before_row(trace_.rows[cursor_], previous_touchdown)) ++cursor_;
    std::size_t first = end, last = end;
    for (; cursor_ < end && before_row(trace_.rows[cursor_], touchdown); ++cursor_) {
      if (trace_.rows[cursor_][t_phase_] != o_.swing_phase) continue;
      if (first == end) first = cursor_;
      last = cursor_;
    }
    if (first == end) return false;  // this seed or step was not traced
    const std::vector<double>& td = trace_.rows[last];
    s.swing_time = td[t_t_] - trace_.rows[first][t_t_];
    s.command = (td[cmd_y_[side]] - target) * outward;
    s.tracking = (td[foot_y_[side]] - td[cmd_y_[side]]) * outward;
    s.command_height = td[cmd_z_[side]] - td[foot_z_[side]];
    return true;
  }

 private:
  const TraceTable& trace_;
  const LandingAnalysisOptions& o_;
  std::size_t t_seed_, t_t_, t_phase_;
  std::size_t foot_y_[2], foot_z_[2], cmd_y_[2], cmd_z_[2];
  std::size_t cursor_ = 0;
};

}  // namespace

bool usesLandingTrace(const TraceTable& trace) {
  for (const char* name : {"seed", "t", "phase", "right_foot_y", "left_foot_y", "right_foot_z", "left_foot_z",
                           "cmd_right_foot_y", "cmd_left_foot_y", "cmd_right_foot_z", "cmd_left_foot_z"})
    if (!trace.has(name)) return false;
  return true;
}

LandingAnalysis analyzeLandings(const TraceTable& log, const TraceTable* trace, const LandingAnalysisOptions& o,
                                const std::string& log_source, const std::string& trace_source) {
  // The edges are the command line's (--edges), not the log's.
  for (std::size_t i = 0; i < o.edges.size(); ++i)
    if (!std::isfinite(o.edges[i]) || (i > 0 && o.edges[i] <= o.edges[i - 1])) {
      std::string given;
      for (const double edge : o.edges) given += (given.empty() ? "" : ",") + metricText(edge);
      throw InputError({"--edges", 0, 0}, "bin edges must be finite and increasing, got " + given);
    }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A hardware log has one run and no seed column.
  const bool seeded = log.has("seed");
  const std::size_t l_seed = seeded ? log.column("seed", log_source) : 0;
  const std::size_t l_step = log.column("step", log_source), l_t = log.column("t", log_source),
                    l_swing = log.column("swing", log_source), l_planned = log.column("planned_y", log_source),
                    l_foot = log.column("foot_y", log_source);
  constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);
  std::size_t l_parts[kParts];
  bool any_part = false;
  for (int k = 0; k < kParts; ++k) {
    l_parts[k] = log.has(kLateralErrorPartNames[static_cast<std::size_t>(k)]) ? log.column(kLateralErrorPartNames[static_cast<std::size_t>(k)], log_source) : kAbsent;
    any_part = any_part || l_parts[k] != kAbsent;
  }
  if (!trace && !any_part)
    throw InputError({log_source, 1, 0},
                     "no y_error_ columns (a log written before them) and no trace.csv with log.trace_dynamics: rerun the experiment, "
                     "or with log.trace_every > 0 and log.trace_dynamics: true");
  std::optional<TraceCursor> traced;
  if (trace) traced.emplace(*trace, o, trace_source);

  const auto seedOf = [&](const std::vector<double>& r) { return seeded ? r[l_seed] : 0.0; };
  std::vector<StepSample> samples;
  for (std::size_t i = 1; i < log.rows.size(); ++i) {
    const std::vector<double>& row = log.rows[i];
    const std::vector<double>& before = log.rows[i - 1];
    if (seedOf(before) != seedOf(row) || row[l_step] <= o.skip_steps) continue;
    const int side = row[l_swing] > 0.5 ? 1 : 0;  // control::index: 0 right, 1 left
    const double target = row[l_planned], stance = before[l_foot];
    const double outward = target >= stance ? 1.0 : -1.0;
    StepSample s;
    s.step = std::abs(target - stance);
    s.landed = (row[l_foot] - target) * outward;
    // Each part is planned - reached: short of the target outward is negative.
    for (int k = 0; k < kParts; ++k) s.parts[k] = l_parts[k] != kAbsent ? -row[l_parts[k]] * outward : nan;
    // With the log's split, only the steps it splits (the swing reached the
    // mid-swing plan), so `landed` and its parts are over the same steps.
    if (any_part && std::isnan(s.parts[0])) continue;
    if (traced) {
      if (!traced->sample(seedOf(row), before[l_t], row[l_t], side, target, outward, s)) continue;
    } else {
      s.swing_time = s.command = s.tracking = s.command_height = nan;
    }
    samples.push_back(s);
  }
  if (samples.empty())
    throw InputError({trace ? trace_source : log_source, 0, 0},
                     "no step to analyse: log.csv has " + std::to_string(log.rows.size()) +
                         " steps (rows, of every seed), and a step counts after each seed's first " +
                         std::to_string(o.skip_steps) + " (--skip) when the step before it gives its stance foot" +
                         (trace ? " and trace.csv holds its swing" : " and the mid-swing plan ran"));

  LandingAnalysis out;
  out.steps = static_cast<int>(samples.size());
  const double inf = std::numeric_limits<double>::infinity();
  // Median of one quantity over the bin's steps (NaN when none has it).
  const auto medianOf = [](const std::vector<const StepSample*>& in, auto field) {
    std::vector<double> values;
    for (const StepSample* s : in)
      if (const double v = field(*s); !std::isnan(v)) values.push_back(v);
    return values.empty() ? std::numeric_limits<double>::quiet_NaN() : median(std::move(values));
  };
  for (std::size_t b = 0; b <= o.edges.size(); ++b) {
    LandingBin bin;
    bin.low = b == 0 ? 0.0 : o.edges[b - 1];
    bin.high = b == o.edges.size() ? inf : o.edges[b];
    std::vector<const StepSample*> in;
    for (const StepSample& s : samples)
      if (s.step >= bin.low && s.step < bin.high) in.push_back(&s);
    bin.steps = static_cast<int>(in.size());
    bin.swing_time = medianOf(in, [](const StepSample& s) { return s.swing_time; });
    bin.landed = medianOf(in, [](const StepSample& s) { return s.landed; });
    bin.command = medianOf(in, [](const StepSample& s) { return s.command; });
    bin.tracking = medianOf(in, [](const StepSample& s) { return s.tracking; });
    bin.command_height = medianOf(in, [](const StepSample& s) { return s.command_height; });
    bin.base_prediction = medianOf(in, [](const StepSample& s) { return s.parts[0]; });
    bin.tilt = medianOf(in, [](const StepSample& s) { return s.parts[1]; });
    bin.unfinished_swing = medianOf(in, [](const StepSample& s) { return s.parts[2]; });
    bin.joint_tracking = medianOf(in, [](const StepSample& s) { return s.parts[3]; });
    bin.estimation = medianOf(in, [](const StepSample& s) { return s.parts[4]; });
    out.bins.push_back(bin);
  }
  return out;
}

}  // namespace pab::runner
