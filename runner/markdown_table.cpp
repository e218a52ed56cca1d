#include "markdown_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pab::runner {

std::string markdownTable(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    if (row.size() > width.size()) width.resize(row.size(), 0);
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out += "|";
    for (std::size_t i = 0; i < width.size(); ++i) {
      const std::string cell = i < rows[r].size() ? rows[r][i] : "";
      out += " " + cell + std::string(width[i] - cell.size(), ' ') + " |";
    }
    out += "\n";
    if (r == 0) {
      out += "|";
      for (const std::size_t w : width) out += std::string(w + 2, '-') + "|";
      out += "\n";
    }
  }
  return out;
}

std::string markdownCell(const std::string& text) {
  std::string cell;
  for (const char c : text) cell += c == '\n' ? std::string(" ") : c == '|' ? std::string("\\|") : std::string(1, c);
  return cell;
}

std::string metricText(double value) {
  if (std::isnan(value)) return "no data";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace pab::runner
