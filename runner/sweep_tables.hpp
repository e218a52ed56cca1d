#pragma once
// The tables of `pab sweep`: sweep.csv (every metric of every point) and the
// Markdown table it prints and writes to sweep.md.

#include <string>
#include <vector>

#include "sweep.hpp"

namespace pab::runner {

// A CSV field: quoted (quotes doubled) when it holds a comma, quote or newline.
std::string csvField(const std::string& text);

// The records of a CSV text as sweep.csv is written (csvField's quoting
// undone); a last line without its newline is a record too.
std::vector<std::vector<std::string>> csvRecords(const std::string& text);

// One row per point: number, axis values, status, run directory (relative
// to the sweep's, `directories[i]` for points[i]), every metric any point
// reported (empty: not reported, or no data).
std::string sweepCsv(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points,
                     const std::vector<std::string>& directories);

// Point, axis values, status and `metrics`, 6 significant digits.
std::string sweepTable(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points,
                       const std::vector<std::string>& metrics);

}  // namespace pab::runner
