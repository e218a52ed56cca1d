#include "lip_residual.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "backends/sim_seed_stats.hpp"
#include "common/input_error.hpp"

namespace pab::runner {

namespace {

std::string withoutUnit(const std::string& name) {
  const std::size_t bracket = name.find(" [");
  return bracket == std::string::npos ? name : name.substr(0, bracket);
}

}  // namespace

std::size_t TraceTable::column(const std::string& name, const std::string& source) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw InputError({source, 1, 0}, "no column '" + name +
                                         "' (run the experiment with log.trace_every > 0 and log.trace_dynamics: true)");
  return static_cast<std::size_t>(it - names.begin());
}

TraceTable readTraceCsv(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError({csv.string(), 0, 0}, "cannot read the file");
  TraceTable table;
  std::string line;
  if (!std::getline(in, line)) throw InputError({csv.string(), 1, 0}, "empty file, expected a CSV header");
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) table.names.push_back(withoutUnit(cell));
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> row;
    row.reserve(table.names.size());
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cell.size())
        throw InputError({csv.string(), number, static_cast<int>(row.size()) + 1},
                         "expected a number, got '" + cell + "'");
      row.push_back(value);
    }
    if (row.size() != table.names.size())
      throw InputError({csv.string(), number, 0}, "expected " + std::to_string(table.names.size()) +
                                                      " values (the header's), got " + std::to_string(row.size()));
    table.rows.push_back(std::move(row));
  }
  return table;
}

LipResidual lipResidual(const TraceTable& trace, const LipResidualOptions& o, const std::string& source) {
  const std::string a(1, o.axis);
  const auto col = [&](const std::string& name) { return trace.column(name, source); };
  const std::size_t t = col("t"), phase = col("phase"), com = col("com_" + a), com_z = col("com_z"),
                    com_vz = col("com_vz");
  const std::size_t foot[2] = {col("right_foot_" + a), col("left_foot_" + a)};
  const std::size_t foot_z[2] = {col("right_foot_z"), col("left_foot_z")};
  const std::size_t force[2] = {col("right_f" + a), col("left_f" + a)};
  const std::size_t force_z[2] = {col("right_fz"), col("left_fz")};

  LipResidual out;
  out.lip_stiffness = o.gravity / o.height;

  // The mass from Newton along z between consecutive rows: F_z is the force of
  // the step ending at a row, so with a row per tick M dv_z = (F_z - M g) dt.
  std::vector<double> masses;
  for (std::size_t k = 1; k < trace.rows.size(); ++k) {
    const auto& r = trace.rows[k];
    const auto& p = trace.rows[k - 1];
    if (p[t] < o.after) continue;
    const double dt = r[t] - p[t], denominator = r[com_vz] - p[com_vz] + o.gravity * dt;
    if (dt > 0.0 && std::abs(denominator) > 1e-9) masses.push_back((r[force_z[0]] + r[force_z[1]]) * dt / denominator);
  }
  out.mass = median(std::move(masses));

  struct Sample {
    double swing_time, offset, stiffness, intercept, normal;
    bool has_stiffness;
  };
  std::vector<Sample> samples;
  double swing_start = 0.0, sxx = 0.0, sxy = 0.0, sx = 0.0, sy = 0.0;
  // A swing counts from its first row; one already under way at `after` (or
  // at the trace's start) has no known start and is skipped.
  bool previous_swing = true, counted = false;
  for (const auto& r : trace.rows) {
    const bool swing = std::lround(r[phase]) == o.swing_phase;
    if (swing && !previous_swing) {
      swing_start = r[t];
      counted = r[t] >= o.after;
      if (counted) ++out.swings;
    }
    previous_swing = swing;
    if (!swing || !counted) continue;
    const int stance = r[force_z[0]] >= r[force_z[1]] ? 0 : 1;  // the loaded foot
    const double d = r[com] - r[foot[stance]];
    const double f = r[force[0]] + r[force[1]], fz = r[force_z[0]] + r[force_z[1]];
    if (fz <= 0.0) continue;
    const double acceleration = f / out.mass;
    const double pivot = r[com] - f / fz * (r[com_z] - r[foot_z[stance]]);
    const double toward_com = d >= 0.0 ? 1.0 : -1.0;
    const bool usable = std::abs(d) >= o.min_offset;
    samples.push_back({r[t] - swing_start, std::abs(d), usable ? acceleration / d : 0.0,
                       toward_com * (pivot - r[foot[stance]]), fz, usable});
    sxx += d * d;
    sxy += d * acceleration;
    sx += d;
    sy += acceleration;
  }
  if (samples.empty())
    throw InputError({source, 0, 0}, "no single-support rows after t = " + std::to_string(o.after) + " s");
  out.samples = static_cast<int>(samples.size());
  const double n = static_cast<double>(samples.size());
  out.fitted_stiffness = (n * sxy - sx * sy) / (n * sxx - sx * sx);

  double longest = 0.0;
  for (const Sample& s : samples) longest = std::max(longest, s.swing_time);
  const int bins = static_cast<int>(std::floor(longest / o.bin)) + 1;
  for (int b = 0; b < bins; ++b) {
    LipResidualBin bin;
    bin.start = b * o.bin;
    bin.end = bin.start + o.bin;
    std::vector<double> stiffness;
    for (const Sample& s : samples) {
      if (s.swing_time < bin.start || s.swing_time >= bin.end) continue;
      ++bin.samples;
      bin.offset += s.offset;
      bin.intercept += s.intercept;
      bin.normal_force += s.normal;
      if (s.has_stiffness) stiffness.push_back(s.stiffness);
    }
    if (bin.samples == 0) continue;
    bin.offset /= bin.samples;
    bin.intercept /= bin.samples;
    bin.normal_force /= bin.samples;
    bin.stiffness = median(std::move(stiffness));
    out.bins.push_back(bin);
  }
  return out;
}

}  // namespace pab::runner
