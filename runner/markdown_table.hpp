#pragma once
// Markdown tables for the terminal and for .md files (compare, sweep): the
// first row is the header, every column padded to its widest cell.

#include <string>
#include <vector>

namespace pab::runner {

std::string markdownTable(const std::vector<std::vector<std::string>>& rows);

// `text` as one table cell: a '|' escaped (it would end the cell), a line
// break as a space (it would end the row).
std::string markdownCell(const std::string& text);

// A metric as the tables show it: 6 significant digits, "no data" for NaN
// (a statistic over nothing).
std::string metricText(double value);

}  // namespace pab::runner
