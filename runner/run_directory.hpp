#pragma once
// A run's home on disk: results/runs/<name>-<UTC time>-s<seed>/ (or --out).
// A directory that exists is never reused or overwritten: creation is one
// mkdir(2), which fails when the name is taken. Files are written atomically
// (temporary file in the same directory, then rename), so a reader never sees
// a half-written summary.json or run.json.

#include <nlohmann/json_fwd.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace pab::runner {

// What run.json records besides the results: which binary, when, how it ended.
enum class RunStatus { running, completed, expectations_failed, interrupted, failed };
std::string_view statusName(RunStatus status);
// The status statusName names; nullopt for any other text.
std::optional<RunStatus> statusFromName(std::string_view name);

struct RunRecord {
  std::string experiment;  // name or file as given on the command line
  std::uint64_t seed = 0;
  std::string command_line;
  std::chrono::system_clock::time_point start;
  std::optional<std::chrono::system_clock::time_point> end;
  RunStatus status = RunStatus::running;
  std::string message;  // why it failed or was interrupted, "" otherwise
};

// "20261212T074700Z" (ISO 8601 basic, UTC, seconds): sorts as text.
std::string utcStamp(std::chrono::system_clock::time_point t);
// "2026-12-12T07:47:00.123Z" for run.json.
std::string utcIso(std::chrono::system_clock::time_point t);

// The binary's identity, fixed at build time: `git describe --always --dirty`
// of the source tree (or "unknown" outside git), CMAKE_BUILD_TYPE, version.
struct BuildInfo {
  std::string version;
  std::string git;
  std::string build_type;
};
const BuildInfo& buildInfo();

class RunDirectory {
 public:
  // Creates `out` if given (an error if it exists), otherwise a fresh
  // <root>/<name>-<stamp>-s<seed>, adding -2, -3, ... if two runs start in the
  // same second. Parents are created as needed. Throws InputError when `out`
  // exists or cannot be made (bad input), std::runtime_error for other
  // filesystem failures.
  static RunDirectory create(const std::filesystem::path& root, std::string_view name,
                             std::uint64_t seed, std::chrono::system_clock::time_point start,
                             const std::optional<std::filesystem::path>& out = std::nullopt);

  // Same, for any base name: <root>/<base>[-2, -3, ...], or exactly `out`.
  static RunDirectory createNamed(const std::filesystem::path& root, const std::string& base,
                                  const std::optional<std::filesystem::path>& out = std::nullopt);

  // Throws the InputError createNamed would when `out` is given and taken:
  // for a command that must know before it starts work (pab compare runs
  // experiments first).
  static void requireFree(const std::optional<std::filesystem::path>& out);

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path figures() const;  // created on first call

  // Writes `relative` (inside the run directory) atomically.
  void writeAtomic(const std::filesystem::path& relative, std::string_view content) const;
  // Pretty-printed JSON, two-space indent, keys in insertion order of `value`.
  void writeJson(const std::filesystem::path& relative, const nlohmann::ordered_json& value) const;
  // run.json from the record and buildInfo().
  void writeRecord(const RunRecord& record) const;
  // The same after a failed write (a full disk): never throws, and rewrites
  // run.json in place when there is no room for a temporary file.
  void writeRecordBestEffort(const RunRecord& record) const noexcept;

 private:
  explicit RunDirectory(std::filesystem::path path) : path_(std::move(path)) {}
  std::filesystem::path path_;
};

// Writes `path` atomically (temporary sibling + fsync + rename). Throws
// std::runtime_error naming the file and errno's text; the temporary is removed.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

}  // namespace pab::runner
