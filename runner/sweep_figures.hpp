#pragma once
// Figures of a sweep: each table metric against the first axis, one curve
// per combination of the other axes' values (gnuplot, from data files beside
// the PNGs, so they can be redrawn).

#include <filesystem>
#include <string>
#include <vector>

#include "sweep.hpp"

namespace pab::runner {

// The axis' key with its unit from the experiment (or robot) schema,
// "noise.delta_max [m]"; the bare label for a key without one ("steps").
std::string axisLabelWithUnit(const SweepAxis& axis);

// figures/<metric>.png and .dat in `directory`, when the first axis' values
// are all numbers and at least two points ran; nothing otherwise. A metric
// with no value at any point (e.g. landing errors of runs that fell before
// any planned step) gets no figure: its name is returned instead.
std::vector<std::string> drawSweepFigures(const std::filesystem::path& directory, const std::vector<SweepAxis>& axes,
                      const std::vector<SweepPoint>& points, const std::vector<std::string>& metrics);

}  // namespace pab::runner
