#include "sweep_tables.hpp"

#include <algorithm>
#include <cmath>

#include "config/value_codec.hpp"
#include "markdown_table.hpp"

namespace pab::runner {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::vector<std::string>> csvRecords(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c != '"') {
        field += c;
      } else if (i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';  // "" inside quotes
        ++i;
      } else {
        quoted = false;
      }
      continue;
    }
    any = true;
    if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(std::move(field));
      field.clear();
      records.push_back(std::move(record));
      record.clear();
      any = false;
    } else {
      field += c;
    }
  }
  if (any || quoted || !field.empty() || !record.empty()) {  // a last line without its newline
    record.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

std::string sweepCsv(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points,
                     const std::vector<std::string>& directories) {
  std::vector<std::string> metrics;
  for (const SweepPoint& p : points)
    for (const auto& [name, value] : p.run.metrics.values)
      if (std::find(metrics.begin(), metrics.end(), name) == metrics.end()) metrics.push_back(name);
  std::string out = "point";
  for (const SweepAxis& axis : axes) out += "," + csvField(axis.label());
  out += ",status,directory";
  for (const std::string& name : metrics) out += "," + name;
  out += "\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    out += std::to_string(points[i].number);
    for (const std::string& value : points[i].values) out += "," + csvField(value);
    out += "," + std::string(statusName(points[i].run.status)) + "," + csvField(directories[i]);
    for (const std::string& name : metrics) {
      const double* v = points[i].run.metrics.find(name);
      out += ",";
      if (v && !std::isnan(*v)) out += config::formatDouble(*v);  // empty: not reported, or no data
    }
    out += "\n";
  }
  return out;
}

namespace {

// The status, with the expectations a point failed: "expectations_failed:
// min_steps, max_lateral_velocity", or why it failed: "failed: cannot write
// ... File too large" (run.json's message, on one line, no cell-ending '|').
std::string statusText(const RunResult& run) {
  std::string text(statusName(run.status));
  if (run.status == RunStatus::failed && !run.message.empty()) return text + ": " + markdownCell(run.message);
  if (run.status != RunStatus::expectations_failed) return text;
  std::string failed;
  for (const Verdict& v : run.verdicts)
    if (!v.passed) failed += (failed.empty() ? "" : ", ") + v.key.substr(v.key.rfind('.') + 1);
  return failed.empty() ? text : text + ": " + failed;
}

}  // namespace

std::string sweepTable(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points,
                       const std::vector<std::string>& metrics) {
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> header{"point"};
  for (const SweepAxis& axis : axes) header.push_back(axis.label());
  header.push_back("status");
  header.insert(header.end(), metrics.begin(), metrics.end());
  cells.push_back(header);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<std::string> row{std::to_string(points[i].number)};
    row.insert(row.end(), points[i].values.begin(), points[i].values.end());
    row.push_back(statusText(points[i].run));
    for (const std::string& name : metrics) {
      const double* v = points[i].run.metrics.find(name);
      row.push_back(v ? metricText(*v) : "-");
    }
    cells.push_back(row);
  }
  return markdownTable(cells);
}

}  // namespace pab::runner
