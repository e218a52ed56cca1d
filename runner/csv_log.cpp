#include "csv_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "config/value_codec.hpp"
#include "markdown_table.hpp"

namespace pab::runner {

CsvLog::CsvLog(const std::filesystem::path& path, const std::vector<LogColumn>& columns)
    : path_(path), out_(path, std::ios::binary) {
  if (!out_) throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  for (std::size_t i = 0; i < columns.size(); ++i) {
    integer_bases_.push_back(columns[i].integer_base);
    if (i) out_ << ',';
    out_ << columns[i].name;
    if (!columns[i].unit.empty()) out_ << " [" << columns[i].unit << ']';
  }
  out_ << '\n';
  throwIfFailed();
}

void CsvLog::row(std::span<const double> values) {
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line_ += ',';
    // The offset is a seed index: a small whole number (else written as it is).
    const bool offset = i < integer_bases_.size() && integer_bases_[i] && values[i] >= 0.0 &&
                        values[i] < 9007199254740992.0 && values[i] == std::floor(values[i]);
    line_ += offset ? std::to_string(*integer_bases_[i] + static_cast<std::uint64_t>(values[i]))
                    : config::formatDouble(values[i]);
  }
  line_ += '\n';
  out_ << line_;
  throwIfFailed();  // the buffer's flush fails here, when the disk is full
  ++rows_;
}

void CsvLog::close() {
  if (!out_.is_open()) return;
  out_.flush();
  throwIfFailed();
  out_.close();
  throwIfFailed();
}

// errno is the failed write(2)'s: nothing ran between it and this check.
void CsvLog::throwIfFailed() {
  if (out_) return;
  const int error = errno;
  out_.close();  // nothing more is written to a file that lost a write
  throw std::runtime_error("cannot write " + path_.string() + ": " +
                           (error ? std::strerror(error) : "write failed"));
}

std::string columnsSection(const std::string& file, const std::vector<LogColumn>& columns) {
  std::vector<std::vector<std::string>> rows{{"column", "unit", "meaning"}};
  // A meaning may hold a '|' ("|planned - actual|").
  for (const LogColumn& c : columns) rows.push_back({c.name, c.unit, markdownCell(c.doc)});
  return "## " + file + "\n\n" + markdownTable(rows) + "\n";
}

}  // namespace pab::runner
