// log.csv's writer: a full disk is an error at the row that meets it, not a
// truncated log under a "completed" run. /dev/full fails every write with
// ENOSPC, as a full disk does.
#include <gtest/gtest.h>

#include <cstdint>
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

// A seed column above 2^53 (no double holds it) is written exactly: the row
// carries the seed index, the column its first seed.
TEST(CsvLog, IntegerColumnIsWrittenExactlyAboveTwoToThe53) {
  pab::test::TempDir tmp;
  const std::uint64_t first = (std::uint64_t{1} << 53) + 1;  // 9007199254740993
  {
    CsvLog log(tmp.path() / "log.csv", {{"seed", "", "", first}, {"t", "s", ""}});
    log.row(std::vector<double>{0.0, 0.5});
    log.row(std::vector<double>{2.0, 1.5});
    log.close();
  }
  EXPECT_EQ(pab::test::readFile(tmp.path() / "log.csv"),
            "seed,t [s]\n9007199254740993,0.5\n9007199254740995,1.5\n");
}

// An offset that is no small whole number is written as the value it is,
// never cast (a fraction would be cut, 2^64 and above undefined).
TEST(CsvLog, IntegerColumnWritesAnythingButAWholeOffsetAsItIs) {
  pab::test::TempDir tmp;
  {
    CsvLog log(tmp.path() / "log.csv", {{"seed", "", "", std::uint64_t{10}}});
    log.row(std::vector<double>{1.0});
    log.row(std::vector<double>{0.5});
    log.row(std::vector<double>{1e30});
    log.row(std::vector<double>{-1.0});
    log.close();
  }
  EXPECT_EQ(pab::test::readFile(tmp.path() / "log.csv"), "seed\n11\n0.5\n1e+30\n-1\n");
}

}  // namespace
