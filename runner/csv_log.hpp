#pragma once
// log.csv and trace.csv: header "name [unit]", then one line per row,
// shortest round-trip numbers (a seed column exactly, as an integer). A write that fails (a full disk) throws at
// the row or the close that sees it, naming the file and the cause, so a run
// never ends "completed" over a truncated log.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "backend.hpp"

namespace pab::runner {

class CsvLog final : public LogSink {
 public:
  // Throws std::runtime_error if `path` cannot be opened.
  CsvLog(const std::filesystem::path& path, const std::vector<LogColumn>& columns);
  void row(std::span<const double> values) override;
  // Flushes and closes; throws std::runtime_error if any write failed.
  void close();
  std::size_t rows() const { return rows_; }

 private:
  void throwIfFailed();
  std::filesystem::path path_;
  std::vector<std::optional<std::uint64_t>> integer_bases_;  // per column, LogColumn::integer_base
  std::ofstream out_;
  std::string line_;
  std::size_t rows_ = 0;
};

// What each column of `file` holds, as a markdown section (columns.md of a
// run directory): name, unit, meaning, from the backend's LogColumn docs, so
// the description cannot drift from the header it describes.
std::string columnsSection(const std::string& file, const std::vector<LogColumn>& columns);

}  // namespace pab::runner
