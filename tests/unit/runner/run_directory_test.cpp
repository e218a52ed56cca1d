#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/input_error.hpp"
#include "run_directory.hpp"
#include "test_files.hpp"

namespace {

using namespace pab::runner;
namespace fs = std::filesystem;

TEST(RunDirectory, NamesAreUniqueAndNeverReused) {
  pab::test::TempDir tmp;
  const auto t = std::chrono::system_clock::from_time_t(1765526400);  // 2025-12-12T08:00:00Z
  const auto a = RunDirectory::create(tmp.path() / "runs", "lip-case2", 1, t);
  const auto b = RunDirectory::create(tmp.path() / "runs", "lip-case2", 1, t);
  EXPECT_EQ(a.path().filename(), "lip-case2-20251212T080000Z-s1");
  EXPECT_EQ(b.path().filename(), "lip-case2-20251212T080000Z-s1-2");
  a.writeAtomic("summary.json", "{}\n");
  // --out onto an existing directory is refused, and leaves it untouched.
  EXPECT_THROW(RunDirectory::create(tmp.path(), "x", 1, t, a.path()), pab::InputError);
  EXPECT_EQ(pab::test::readFile(a.path() / "summary.json"), "{}\n");
  // A trailing separator names the same directory (not a directory inside it).
  const auto c = RunDirectory::create(tmp.path(), "x", 1, t, tmp.path() / "deep" / "c" / "");
  EXPECT_EQ(c.path(), tmp.path() / "deep" / "c");
  EXPECT_TRUE(fs::is_directory(tmp.path() / "deep" / "c"));
  EXPECT_THROW(RunDirectory::create(tmp.path(), "x", 1, t, tmp.path() / "deep" / "c" / ""), pab::InputError);
}

TEST(RunDirectory, AtomicWriteLeavesNoTemporaryAndReplacesWhole) {
  pab::test::TempDir tmp;
  const auto dir = RunDirectory::create(tmp.path(), "x", 3, std::chrono::system_clock::now(), tmp.path() / "out");
  dir.writeAtomic("a.txt", "first");
  dir.writeAtomic("a.txt", "second");
  EXPECT_EQ(pab::test::readFile(dir.path() / "a.txt"), "second");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST(RunDirectory, RunRecordHasTheBuildAndTheOutcome) {
  pab::test::TempDir tmp;
  const auto dir = RunDirectory::create(tmp.path(), "x", 3, std::chrono::system_clock::now(), tmp.path() / "out");
  RunRecord r;
  r.experiment = "lip-case2";
  r.seed = 3;
  r.start = std::chrono::system_clock::from_time_t(0);
  r.end = r.start + std::chrono::milliseconds(1500);
  r.status = RunStatus::interrupted;
  dir.writeRecord(r);
  const auto j = nlohmann::json::parse(pab::test::readFile(dir.path() / "run.json"));
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_EQ(j["exit_code"], 130);
  EXPECT_EQ(j["start_utc"], "1970-01-01T00:00:00.000Z");
  EXPECT_EQ(j["end_utc"], "1970-01-01T00:00:01.500Z");
  EXPECT_FALSE(j["git"].get<std::string>().empty());
  EXPECT_FALSE(j["build_type"].get<std::string>().empty());
}

}  // namespace

// A write that fails (here the rename onto a directory in the way) names the
// file and the cause, and leaves no temporary behind.
TEST(RunDirectory, FailedAtomicWriteRemovesItsTemporary) {
  pab::test::TempDir tmp;
  const auto dir = RunDirectory::create(tmp.path(), "x", 3, std::chrono::system_clock::now(), tmp.path() / "out");
  fs::create_directories(dir.path() / "summary.json" / "in-the-way");
  try {
    dir.writeAtomic("summary.json", "{}\n");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path() / "summary.json").string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / ".summary.json.tmp"));
}

// After a failed write the run is marked failed, with its reason.
TEST(RunDirectory, BestEffortRecordMarksTheRunFailed) {
  pab::test::TempDir tmp;
  const auto dir = RunDirectory::create(tmp.path(), "x", 3, std::chrono::system_clock::now(), tmp.path() / "out");
  RunRecord record;
  record.start = std::chrono::system_clock::now();
  dir.writeRecord(record);
  record.status = RunStatus::failed;
  record.message = "cannot write log.csv: No space left on device";
  dir.writeRecordBestEffort(record);
  const auto j = nlohmann::json::parse(pab::test::readFile(dir.path() / "run.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["exit_code"], 1);
  EXPECT_EQ(j["message"], record.message);
}

// With no room for a temporary (here a directory stands at its name), the
// record overwrites run.json in place, within its length: whole JSON, status
// failed, the message shortened to fit.
TEST(RunDirectory, BestEffortRecordWithoutATemporaryStaysWholeJson) {
  pab::test::TempDir tmp;
  const auto dir = RunDirectory::create(tmp.path(), "x", 3, std::chrono::system_clock::now(), tmp.path() / "out");
  RunRecord record;
  record.start = std::chrono::system_clock::now();
  dir.writeRecord(record);
  const auto size = fs::file_size(dir.path() / "run.json");
  fs::create_directory(dir.path() / ".run.json.tmp");
  record.status = RunStatus::failed;
  for (const std::size_t length : {2u, 4000u}) {
    record.message = "cannot write log.csv: " + std::string(length, 'x');
    dir.writeRecordBestEffort(record);
    EXPECT_EQ(fs::file_size(dir.path() / "run.json"), size) << length;
    const auto j = nlohmann::json::parse(pab::test::readFile(dir.path() / "run.json"));
    EXPECT_EQ(j["status"], "failed") << length;
    const std::string message = j["message"];
    EXPECT_EQ(message.find("cannot write log.csv: xx"), 0u) << message;
    if (length == 2u) EXPECT_EQ(message, record.message);
    else EXPECT_TRUE(message.ends_with("...")) << message;
  }
}

// --out taken by something else than a directory says what takes it.
TEST(RunDirectory, TakenOutSaysWhatTakesTheName) {
  pab::test::TempDir tmp;
  const auto t = std::chrono::system_clock::now();
  const auto reason = [&](const fs::path& out) {
    try {
      RunDirectory::create(tmp.path(), "x", 1, t, out);
    } catch (const pab::InputError& e) {
      return e.reason();
    }
    return std::string("no error");
  };
  tmp.write("afile", "x");
  fs::create_symlink(tmp.path() / "nowhere", tmp.path() / "dangling");
  EXPECT_EQ(reason(tmp.path() / "afile" / "").find("a file of that name exists, not a directory"), 0u);
  EXPECT_EQ(reason(tmp.path() / "afile").find("a file of that name exists, not a directory"), 0u);
  EXPECT_EQ(reason(tmp.path() / "dangling").find("a symbolic link of that name exists (to " +
                                                 (tmp.path() / "nowhere").string() + ", which does not exist)"),
            0u);
  EXPECT_THROW(RunDirectory::requireFree(tmp.path() / "dangling"), pab::InputError);
  fs::create_directories(tmp.path() / "adir");
  EXPECT_EQ(reason(tmp.path() / "adir").find("output directory exists"), 0u);
  // A name that cannot be looked at (here through a symbolic-link loop) is
  // said so, not taken for an existing file.
  fs::create_symlink(tmp.path() / "loop", tmp.path() / "loop");
  try {
    RunDirectory::requireFree(tmp.path() / "loop" / "run");
    ADD_FAILURE() << "no error";
  } catch (const pab::InputError& e) {
    EXPECT_EQ(e.reason().find("cannot look at the output directory: "), 0u) << e.reason();
  }
}
