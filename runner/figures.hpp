#pragma once
// Figures drawn by gnuplot (pngcairo) from the data files of a run, so the
// PNGs can always be redrawn from what the run directory holds. A missing
// gnuplot is reported on stderr and leaves figures/ empty; it never fails a run.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pab::runner {

// Each column of a CSV file's header by its name without the unit ("t" for
// "t [s]"), numbered from 1 as gnuplot's "using" counts; empty when the file
// is missing or empty.
std::map<std::string, int> csvColumnNumbers(const std::filesystem::path& csv);

// gnuplot's "using" columns (1-based, as text) of the lateral state in a
// log.csv, found by the header's names: the backends lay their logs out
// differently (lip: time, y, ydot; sim and hardware: t, com_y, com_vy).
// nullopt when the file or one of them is missing. A log of several seeds
// is drawn for its first seed only.
struct LateralColumns {
  std::string time, y, ydot;
  std::string seed;        // its column, empty without one
  std::string first_seed;  // the first row's seed: what the run figures draw
  std::string y_name;      // "y" (backend lip's CoM) or "com_y" (the closed loops' base)
};
std::optional<LateralColumns> lateralColumns(const std::filesystem::path& log);

// figures/lateral_phase.png (y velocity over y at the switches) and
// figures/lateral_position.png (y over time) from log.csv, its columns found
// by name; `note` is appended to the titles (an oracle run says so), and
// `estimated` (backend hardware, whose log holds the robot's estimate of the
// base) calls the base "base (estimated)".
void drawRunFigures(const std::filesystem::path& run_directory, bool has_rows, const std::string& note = "",
                    bool estimated = false);
// The gnuplot script drawRunFigures runs for a log with `columns`.
std::string runFiguresScript(const std::filesystem::path& run_directory, const LateralColumns& columns,
                             const std::string& note, bool estimated);

// Overlays: the same two figures with one curve per run, into `out_dir`.
void drawCompareFigures(const std::vector<std::filesystem::path>& runs,
                        const std::vector<std::string>& labels,
                        const std::filesystem::path& out_dir);

// Runs gnuplot on `script`; false (with a note on stderr) if it failed.
bool runGnuplot(const std::string& script);

}  // namespace pab::runner
