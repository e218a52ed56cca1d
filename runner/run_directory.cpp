#include "run_directory.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/input_error.hpp"
#include "common/write_all.hpp"
#include "git_identity.hpp"

#ifndef PAB_VERSION
#define PAB_VERSION "unknown"
#endif
#ifndef PAB_BUILD_TYPE
#define PAB_BUILD_TYPE "unknown"
#endif

namespace pab::runner {

namespace fs = std::filesystem;

std::string_view statusName(RunStatus status) {
  switch (status) {
    case RunStatus::running: return "running";
    case RunStatus::completed: return "completed";
    case RunStatus::expectations_failed: return "expectations_failed";
    case RunStatus::interrupted: return "interrupted";
    case RunStatus::failed: return "failed";
  }
  return "unknown";
}

std::optional<RunStatus> statusFromName(std::string_view name) {
  for (const RunStatus status : {RunStatus::running, RunStatus::completed, RunStatus::expectations_failed,
                                 RunStatus::interrupted, RunStatus::failed})
    if (statusName(status) == name) return status;
  return std::nullopt;
}

static std::tm utcTm(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  return tm;
}

std::string utcStamp(std::chrono::system_clock::time_point t) {
  const std::tm tm = utcTm(t);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y%m%dT%H%M%SZ", &tm);
  return buffer;
}

std::string utcIso(std::chrono::system_clock::time_point t) {
  const std::tm tm = utcTm(t);
  char buffer[48];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%S", &tm);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count() % 1000;
  char fraction[8];
  std::snprintf(fraction, sizeof fraction, ".%03dZ", static_cast<int>(ms));
  return std::string(buffer) + fraction;
}

const BuildInfo& buildInfo() {
  static const BuildInfo info{PAB_VERSION, gitDescribe(), PAB_BUILD_TYPE};
  return info;
}

// mkdir(2) is the atomic "claim this name": it fails with EEXIST if taken.
static bool claim(const fs::path& path) {
  if (::mkdir(path.c_str(), 0777) == 0) return true;
  if (errno == EEXIST) return false;
  throw std::runtime_error("cannot create " + path.string() + ": " + std::strerror(errno));
}

RunDirectory RunDirectory::create(const fs::path& root, std::string_view name, std::uint64_t seed,
                                  std::chrono::system_clock::time_point start,
                                  const std::optional<fs::path>& out) {
  return createNamed(root, std::string(name) + "-" + utcStamp(start) + "-s" + std::to_string(seed), out);
}

namespace {

// "runs/a/" names the directory runs/a: its parent is runs, not runs/a.
fs::path outDirectory(const fs::path& out) {
  const fs::path dir = out.filename().empty() ? out.parent_path() : out;
  if (dir.empty()) throw InputError({"--out", 0, 0}, "the output directory's name is empty");
  return dir;
}

// What stands at the name (not what a link there points to: a dangling
// link also takes the name).
std::string whatTakes(const fs::path& dir) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(dir, error);
  if (status.type() == fs::file_type::directory) return "output directory exists";
  if (status.type() == fs::file_type::symlink) {
    const fs::path target = fs::read_symlink(dir, error);
    return "a symbolic link of that name exists (to " + target.string() +
           (fs::exists(dir, error) ? "" : ", which does not exist") + ")";
  }
  return "a file of that name exists, not a directory";
}

InputError outTaken(const fs::path& out) {
  return InputError({out.string(), 0, 0},
                    whatTakes(outDirectory(out)) + "; runs are never overwritten (choose another --out)");
}

}  // namespace

void RunDirectory::requireFree(const std::optional<fs::path>& out) {
  if (!out) return;
  std::error_code error;
  const fs::file_status status = fs::symlink_status(outDirectory(*out), error);
  if (status.type() == fs::file_type::not_found) return;
  if (error)  // EACCES, ELOOP, ...: nothing is known to stand there
    throw InputError({out->string(), 0, 0}, "cannot look at the output directory: " + error.message());
  throw outTaken(*out);
}

RunDirectory RunDirectory::createNamed(const fs::path& root, const std::string& base,
                                       const std::optional<fs::path>& out) {
  if (out) {
    const fs::path dir = outDirectory(*out);
    bool claimed = false;
    try {
      if (dir.has_parent_path()) fs::create_directories(dir.parent_path());
      claimed = claim(dir);
    } catch (const std::exception& e) {  // a bad --out is bad input, not a failed run
      throw InputError({out->string(), 0, 0}, std::string("cannot create the output directory: ") + e.what());
    }
    if (!claimed) throw outTaken(*out);
    return RunDirectory(dir);
  }
  fs::create_directories(root);
  for (int suffix = 1;; ++suffix) {
    fs::path candidate = root / (suffix == 1 ? base : base + "-" + std::to_string(suffix));
    if (claim(candidate)) return RunDirectory(candidate);
  }
}

fs::path RunDirectory::figures() const {
  fs::path dir = path_ / "figures";
  fs::create_directories(dir);
  return dir;
}

namespace {

std::runtime_error writeError(const fs::path& path, int error) {
  return std::runtime_error("cannot write " + path.string() + ": " + std::strerror(error));
}

}  // namespace

void writeFileAtomic(const fs::path& path, std::string_view content) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp");
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw writeError(tmp, errno);
  // fsync and close report a full disk too (delayed allocation, NFS).
  const bool written = pab::writeAll(fd, content.data(), content.size()) && ::fsync(fd) == 0;
  const int error = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    const int cause = written ? errno : error;
    ::unlink(tmp.c_str());  // no temporary left behind
    throw writeError(path, cause);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int cause = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename to " + path.string() + ": " + std::strerror(cause));
  }
}

void RunDirectory::writeAtomic(const fs::path& relative, std::string_view content) const {
  writeFileAtomic(path_ / relative, content);
}

void RunDirectory::writeJson(const fs::path& relative, const nlohmann::ordered_json& value) const {
  writeAtomic(relative, value.dump(2) + "\n");
}

static nlohmann::ordered_json recordJson(const RunRecord& record) {
  nlohmann::ordered_json j;
  j["experiment"] = record.experiment;
  j["seed"] = record.seed;
  j["command_line"] = record.command_line;
  j["pab_version"] = buildInfo().version;
  j["git"] = buildInfo().git;
  j["build_type"] = buildInfo().build_type;
  j["start_utc"] = utcIso(record.start);
  j["end_utc"] = record.end ? nlohmann::ordered_json(utcIso(*record.end)) : nlohmann::ordered_json();
  j["status"] = std::string(statusName(record.status));
  switch (record.status) {
    case RunStatus::running: j["exit_code"] = nullptr; break;
    case RunStatus::completed: j["exit_code"] = 0; break;
    case RunStatus::expectations_failed: j["exit_code"] = 1; break;
    case RunStatus::interrupted: j["exit_code"] = 130; break;  // 128 + SIGINT, as shells report it
    case RunStatus::failed: j["exit_code"] = 1; break;
  }
  if (!record.message.empty()) j["message"] = record.message;
  return j;
}

void RunDirectory::writeRecord(const RunRecord& record) const { writeJson("run.json", recordJson(record)); }

void RunDirectory::writeRecordBestEffort(const RunRecord& record) const noexcept {
  try {
    writeRecord(record);
    return;
  } catch (const std::exception&) {
  }
  // No room for a temporary: the record overwrites run.json in place, within
  // the length it has (compact, its message shortened to fit, padded with
  // blanks), so a full disk can neither empty it nor cut it half-way.
  const fs::path file = path_ / "run.json";
  std::error_code error;
  const std::uintmax_t size = fs::file_size(file, error);
  if (error) return;
  try {
    nlohmann::ordered_json j = recordJson(record);
    std::string text = j.dump();
    for (std::string message = record.message; text.size() >= size && !message.empty();) {
      message.resize(message.size() > text.size() - size + 4 ? message.size() - (text.size() - size + 4) : 0);
      j["message"] = message + "...";
      text = j.dump();
    }
    if (text.size() >= size) text = R"({"status":"failed"})";
    if (text.size() >= size) return;
    text.append(size - text.size() - 1, ' ');
    text += '\n';
    const int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return;
    (void)pab::writeAll(fd, text.data(), text.size());
    ::close(fd);
  } catch (...) {  // noexcept: the run's own error is what the caller reports
  }
}

}  // namespace pab::runner
