#pragma once
// log.csv and trace.csv: header "name [unit]", then one line per row,
// shortest round-trip numbers. A write that fails (a full disk) throws at
// the row or the close that sees it, naming the file and the cause, so a run
// never ends "completed" over a truncated log.

#include <cstddef>
#include <filesystem>
#include <fstream>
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
  std::ofstream out_;
  std::string line_;
  std::size_t rows_ = 0;
};

}  // namespace pab::runner
