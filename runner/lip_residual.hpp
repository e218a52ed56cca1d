#pragma once
// How far a simulated run's single support is from the linear inverted
// pendulum the planner predicts with (paper Eq. 11-14): read from a trace.csv
// written with log.trace_dynamics. In single support a LIP's ground force
// points from the stance foot at the CoM, so
//   - the CoM acceleration per metre of CoM offset from the stance foot, its
//     "stiffness" F_a / (M d), is g / h at every instant, and
//   - the line through the CoM along the ground force meets the ground at the
//     stance foot (the centroidal moment pivot, CMP, is the centre of pressure).
// Where the CMP lies elsewhere, the gravity moment changes the whole-body
// angular momentum instead of accelerating the CoM. Both are reported per bin
// of time since the swing began, along one horizontal axis.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace pab::runner {

// A CSV table by column: names without their "[unit]" suffix.
struct TraceTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  // Index of a column; throws pab::InputError naming `source` when absent.
  std::size_t column(const std::string& name, const std::string& source) const;
  bool has(const std::string& name) const { return std::find(names.begin(), names.end(), name) != names.end(); }
};

// Reads trace.csv (header + numeric rows). Throws pab::InputError at the
// offending line.
TraceTable readTraceCsv(const std::filesystem::path& csv);

struct LipResidualOptions {
  char axis = 'y';          // 'x' or 'y'
  double gravity = 9.81;    // [m/s^2] the planner's
  double height = 0.89;     // [m] the planner's LIP height
  double after = 0.0;       // [s] rows before this time are ignored (start-up, base held)
  double bin = 0.03;        // [s] width of the swing-time bins
  double min_offset = 0.005;  // [m] smaller CoM offsets give no stiffness sample (it is F / d)
  int swing_phase = 5;      // the trace's `phase` value of single support (control::WalkPhase::Swing)
};

struct LipResidualBin {
  double start = 0.0, end = 0.0;  // [s] since the swing began
  int samples = 0;
  double offset = 0.0;     // [m] mean |CoM - stance foot|
  double stiffness = 0.0;  // [1/s^2] median of F_a / (M d); the LIP: g / h
  double intercept = 0.0;  // [m] mean CMP minus the stance foot, + toward the CoM (the LIP: 0)
  double normal_force = 0.0;  // [N] mean vertical ground force
};

struct LipResidual {
  double mass = 0.0;            // [kg] from the trace: median of F_z dt / (dv_z + g dt), exact at log.trace_every 1
  double lip_stiffness = 0.0;   // [1/s^2] g / h
  double fitted_stiffness = 0.0;  // [1/s^2] least squares of F_a / M against d over all samples
  int samples = 0;
  int swings = 0;
  std::vector<LipResidualBin> bins;
};

// Throws pab::InputError (naming `source`) when a needed column is missing or
// no single-support row lies after `after`.
LipResidual lipResidual(const TraceTable& trace, const LipResidualOptions& options, const std::string& source);

}  // namespace pab::runner
