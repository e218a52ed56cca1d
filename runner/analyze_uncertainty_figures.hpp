#pragma once
// Fig. 5 of the paper for `pab analyze uncertainty`: data files, a gnuplot
// script, and the PNGs gnuplot renders from them, all in <run>/figures/.
//   fig5a_phase.png        phase trajectories of 8 steps from three states
//   fig5b_uncertainty.png  feasible region and the Eq. 30 balls

#include <string>
#include <vector>

#include "planner/uncertainty.hpp"
#include "run_directory.hpp"

namespace pab::runner {

struct UncertaintySetting {
  planner::ErrorBounds errors;
  planner::BallBounds ball;
  bool inside_feasible = false;
};

// One phase trajectory: the switching states and the continuous LIP flow
// (position, velocity) sampled between them. Coordinates relative to the target.
struct PhaseTrajectory {
  Eigen::Vector2d start;
  std::vector<Eigen::Vector2d> switches;  // x_0 ... x_steps
  std::vector<Eigen::Vector2d> flow;      // samples_per_step + 1 per step
};

PhaseTrajectory phaseTrajectory(const planner::UncertaintyAnalysis& analysis,
                                const Eigen::Vector2d& start, int steps, int samples_per_step);

struct FigureOutcome {
  bool rendered = false;      // gnuplot ran and succeeded
  std::string message;        // why not, for stderr
  std::vector<std::string> pngs;  // relative to the run directory
};

// Writes the data and script (atomically), then runs gnuplot if it exists.
FigureOutcome writeUncertaintyFigures(const RunDirectory& run,
                                      const planner::UncertaintyAnalysis& analysis,
                                      const std::vector<UncertaintySetting>& settings,
                                      char axis);

}  // namespace pab::runner
