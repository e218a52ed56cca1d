// log.csv's writer: a full disk is an error at the row that meets it, not a
// truncated log under a "completed" run. /dev/full fails every write with
// ENOSPC, as a full disk does.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "csv_log.hpp"
#include "test_files.hpp"

namespace {

using namespace pab::runner;

TEST(CsvLog, FullDiskThrowsNamingTheFileAndTheCause) {
  const std::vector<LogColumn> columns{{"t", "s", ""}, {"x", "m", ""}};
  std::string message;
  try {
    CsvLog log("/dev/full", columns);
    const std::vector<double> row{1.25, -3.5};
    for (int i = 0; i < 100000; ++i) log.row(row);  // far more than a stream's buffer
    log.close();
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("/dev/full"), std::string::npos) << message;
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
}

TEST(CsvLog, CloseReportsAWriteTheBufferHeld) {
  CsvLog log("/dev/full", {{"t", "s", ""}});
  log.row(std::vector<double>{1.0});  // still in the buffer
  EXPECT_THROW(log.close(), std::runtime_error);
}

TEST(CsvLog, WritesHeaderAndRows) {
  pab::test::TempDir tmp;
  {
    CsvLog log(tmp.path() / "log.csv", {{"t", "s", ""}, {"n", "", ""}});
    log.row(std::vector<double>{0.5, 2.0});
    log.close();
    EXPECT_EQ(log.rows(), 1u);
  }
  EXPECT_EQ(pab::test::readFile(tmp.path() / "log.csv"), "t [s],n\n0.5,2\n");
}

}  // namespace
