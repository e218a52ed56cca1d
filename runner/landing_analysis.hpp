#pragma once
// Why a simulated run's feet land where they do: per step, from log.csv (the
// planned and the true landing) and a trace.csv written with
// log.trace_dynamics (the true feet and where the commanded joints put them,
// tick by tick). At each touch-down the lateral landing error splits into
//   command short  = where the commanded joints put the swing foot, minus the
//                    target (the joint trajectory has not arrived yet, e.g.
//                    because the swing ended early), and
//   tracking       = the true foot minus the commanded one (the servos),
// both measured outward (away from the stance foot, the step's direction), so
// negative is short. Steps are binned by the planned lateral step, the
// target's lateral distance from the stance foot.
// A log with the controller's split (its y_error_ columns,
// control/landing_error_parts.hpp) also gives, per step and without a trace,
//   base prediction, tilt, unfinished swing, joint tracking and estimation,
// signed the same way; they add up to `landed`. Without a trace the
// trace's columns are NaN.

#include <string>
#include <vector>

#include "lip_residual.hpp"

namespace pab::runner {

struct LandingAnalysisOptions {
  int skip_steps = 10;  // first steps of each seed left out (the run's sim.skip_steps)
  std::vector<double> edges{0.1, 0.15, 0.2, 0.25};  // [m] bin edges of the planned lateral step
  int swing_phase = 5;  // the trace's `phase` value of single support (control::WalkPhase::Swing)
};

struct LandingBin {
  double low = 0.0, high = 0.0;  // [m] planned lateral step in [low, high)
  int steps = 0;
  // Medians over the bin's steps:
  double swing_time = 0.0;     // [s] from the first to the last single-support row of the swing
  double landed = 0.0;         // [m] true landing minus target, lateral, + outward
  double command = 0.0;        // [m] commanded foot at the touch-down minus target, lateral, + outward
  double tracking = 0.0;       // [m] true minus commanded foot at the touch-down, lateral, + outward
  double command_height = 0.0;  // [m] commanded minus true foot height at the touch-down
  // The log's split of `landed` (NaN when the log has no y_error_ columns):
  double base_prediction = 0.0;   // [m] the base not where the planner predicted
  double tilt = 0.0;              // [m] the base's tilt, less Eq. 31's correction
  double unfinished_swing = 0.0;  // [m] the contact before the trajectory's end
  double joint_tracking = 0.0;    // [m] the joints short of their command (estimated kinematics)
  double estimation = 0.0;        // [m] the estimated foot's error
};

struct LandingAnalysis {
  int steps = 0;  // steps analysed (a stance foot before them, after skip_steps; split by the log or traced)
  std::vector<LandingBin> bins;  // edges.size() + 1 bins; empty ones have steps 0 and NaN medians
};

// Whether a trace has what the trace's columns need (log.trace_dynamics).
bool usesLandingTrace(const TraceTable& trace);

// log: the run's log.csv; trace: its trace.csv when it has the
// log.trace_dynamics columns (usesLandingTrace), else null (then the log must
// have the y_error_ columns). Throws pab::InputError (naming the files) when
// a needed column is missing or no step can be analysed, and at --edges when
// the edges are not increasing.

LandingAnalysis analyzeLandings(const TraceTable& log, const TraceTable* trace, const LandingAnalysisOptions& options,
                                const std::string& log_source, const std::string& trace_source);

}  // namespace pab::runner
