// A sweep point's status: run.json's verdict when it has one, otherwise
// inferred from the child's exit code and summary.json.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include "run_directory.hpp"
#include "sweep_point_result.hpp"
#include "test_files.hpp"

namespace {

using namespace pab::runner;

constexpr const char* kCompleteSummary = R"({"complete": true, "passed": false, "metrics": {"survival_rate": 1.0}})";

// A point's run directory holding `summary` (none if empty) and, if given,
// run.json as runExperiment writes it with `status`.
class PointDirectory {
 public:
  PointDirectory(const std::string& summary, std::optional<RunStatus> status) {
    const RunDirectory dir = RunDirectory::createNamed(tmp_.path(), "point");
    path_ = dir.path();
    if (!summary.empty()) dir.writeAtomic("summary.json", summary);
    if (status) {
      RunRecord record;
      record.status = *status;
      dir.writeRecord(record);
    }
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  pab::test::TempDir tmp_;
  std::filesystem::path path_;
};

TEST(SweepPointResult, RunJsonFailedWinsOverACompleteSummaryAndExitOne) {
  // The summary was written whole, then a later write failed.
  const PointDirectory point(kCompleteSummary, RunStatus::failed);
  const RunResult run = readPointResult(point.path(), 1);
  EXPECT_EQ(run.status, RunStatus::failed);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.metrics.find("survival_rate"), nullptr);  // what it measured is still read
}

TEST(SweepPointResult, RecordedOutcomesAreKept) {
  EXPECT_EQ(readPointResult(PointDirectory(kCompleteSummary, RunStatus::completed).path(), 0).status,
            RunStatus::completed);
  EXPECT_EQ(readPointResult(PointDirectory(kCompleteSummary, RunStatus::expectations_failed).path(), 1).status,
            RunStatus::expectations_failed);
  EXPECT_EQ(readPointResult(PointDirectory(kCompleteSummary, RunStatus::interrupted).path(), 130).status,
            RunStatus::interrupted);
}

TEST(SweepPointResult, NoSummaryIsAFailedPoint) {
  EXPECT_EQ(readPointResult(PointDirectory("", RunStatus::running).path(), 1).status, RunStatus::failed);
  EXPECT_EQ(readPointResult(PointDirectory("", std::nullopt).path(), 0).status, RunStatus::failed);
}

TEST(SweepPointResult, WithoutARecordedVerdictTheExitCodeDecides) {
  const std::string incomplete = R"({"complete": false})";
  // No run.json, and one still "running" (the child died mid-run): inferred.
  for (const std::optional<RunStatus> recorded : {std::optional<RunStatus>{}, std::optional(RunStatus::running)}) {
    EXPECT_EQ(readPointResult(PointDirectory(kCompleteSummary, recorded).path(), 0).status, RunStatus::completed);
    EXPECT_EQ(readPointResult(PointDirectory(kCompleteSummary, recorded).path(), 1).status,
              RunStatus::expectations_failed);
    EXPECT_EQ(readPointResult(PointDirectory(incomplete, recorded).path(), 1).status, RunStatus::failed);
    EXPECT_EQ(readPointResult(PointDirectory(kCompleteSummary, recorded).path(), 130).status, RunStatus::interrupted);
    EXPECT_EQ(readPointResult(PointDirectory(kCompleteSummary, recorded).path(), 3).status, RunStatus::failed);
  }
}

TEST(SweepPointResult, AnUnreadableRunJsonFallsBackToTheExitCode) {
  const PointDirectory point(kCompleteSummary, std::nullopt);
  std::ofstream(point.path() / "run.json") << "{\"status\": \"fail";  // cut short
  EXPECT_EQ(readPointResult(point.path(), 1).status, RunStatus::expectations_failed);
  std::ofstream(point.path() / "run.json") << R"({"status": "exploded"})";
  EXPECT_EQ(readPointResult(point.path(), 1).status, RunStatus::expectations_failed);
}

TEST(RunStatusName, ReadsBackEveryName) {
  for (const RunStatus status : {RunStatus::running, RunStatus::completed, RunStatus::expectations_failed,
                                 RunStatus::interrupted, RunStatus::failed})
    EXPECT_EQ(statusFromName(statusName(status)), status);
  EXPECT_EQ(statusFromName("unknown"), std::nullopt);
}

}  // namespace
