#pragma once
// What one seed of backend `sim` leaves for the experiment's metrics, and its
// encoding as one message of doubles, in which a worker process sends it to
// the parent (sim_backend_workers.cpp). Internal to runner/backends.

#include <cstddef>
#include <type_traits>
#include <vector>

#include "backends/landing_error_columns.hpp"
#include "backends/sim_backend.hpp"

namespace pab::runner {

// Numbers (all doubles, so they travel as raw bytes) and the rows of log.csv
// and trace.csv the seed produced.
struct SimStepBackend::SeedOutcome {
  struct Numbers {
    double steps = 0, survived = 0, fallen = 0, fall_time = -1, fall_step = -1;
    double interrupted = 0;  // stopped by the user before its steps or a fall: neither survived nor failed
    double peak_ydot = 0, max_estimation = 0;
    double observation_nominal = 0, observation_high = 0, observation_max = 0;
    double median_landing = 0, median_landing_estimated = 0, median_landing_within_reach = 0, high_landing = 0;
    double max_ydot = 0, max_landing = 0, cadence = 0, qp_solved = 0, qp_condensed = 0, qp_failures = 0, max_y = 0, max_step = 0;
    double touchdown_height_range = 0, typical_window_ydot = 0;
    double max_ydot_ticks = 0, typical_window_ydot_ticks = 0;  // the true base at every tick, not the switches
    double rms_y_error_parts[kLateralErrorPartNames.size()] = {};  // the log's y_error_ parts after the skip, RMS
  } n;
  static_assert(std::is_standard_layout_v<Numbers> && sizeof(Numbers) % sizeof(double) == 0,
                "Numbers travels between processes as raw doubles");
  std::vector<std::vector<double>> log_rows, trace_rows;
};

// [seed, numbers..., #log rows, rows..., #trace rows, rows...], each row
// [width, values...].
std::vector<double> encodeSeedOutcome(std::size_t seed, const SimStepBackend::SeedOutcome& outcome);
// The inverse: the seed index, its outcome written into `outcome`. Throws
// std::runtime_error on a message that does not parse to its end.
std::size_t decodeSeedOutcome(const std::vector<double>& message, SimStepBackend::SeedOutcome& outcome);

}  // namespace pab::runner
