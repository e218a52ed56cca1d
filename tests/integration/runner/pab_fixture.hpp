#pragma once
// The fixture of the command-level tests: `pab` as a user runs it, from an
// empty temporary directory outside the repository (PAB_BINARY is the built
// binary, defined per test target).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace pab_test {

namespace fs = std::filesystem;

inline std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A CSV file of fields without quotes or commas (log.csv, sweep.csv), as rows of fields.
inline std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readFile(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream fields_in(line);
    for (std::string field; std::getline(fields_in, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();  // a last field left empty
    rows.push_back(fields);
  }
  return rows;
}

// Starts `pab ARGS` in `dir` (stdout and stderr to out.txt), waits until
// `watched` exists and holds `needle` (an event: up to 2 min on a loaded
// host), then sends `signal`; returns the exit status.
inline int startAndSignal(const fs::path& dir, std::vector<std::string> args, const fs::path& watched, int signal,
                          const std::string& needle = "") {
  args.insert(args.begin(), PAB_BINARY);
  const pid_t child = fork();
  if (child < 0) return -1;
  if (child == 0) {
    setpgid(0, 0);  // its own group, so the fallback below stops its children too
    if (chdir(dir.c_str()) != 0) _exit(99);
    const int fd = ::open("out.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) _exit(97);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(PAB_BINARY, argv.data());
    _exit(98);
  }
  const auto ready = [&] {
    if (!fs::exists(watched)) return false;
    if (needle.empty()) return true;
    std::ifstream in(watched, std::ios::binary);  // its head only: the file may be growing fast
    std::string head(1 << 20, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head.find(needle) != std::string::npos;
  };
  for (int i = 0; i < 4800 && !ready(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  kill(child, signal);
  // A pab that ignores the signal fails the test (killed: not WIFEXITED)
  // instead of running on: the runs these tests stop are sized never to end.
  int status = 0;
  for (int i = 0; i < 2400; ++i) {  // up to 60 s, a loaded host's stop
    if (waitpid(child, &status, WNOHANG) == child) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  kill(-child, SIGKILL);
  waitpid(child, &status, 0);
  return status;
}

class PabCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("pab-cmd-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  struct Result {
    int code;
    std::string out, err;
  };
  // Runs `pab args` in the temp directory, stdout and stderr captured.
  Result pab(const std::string& args) {
    const std::string cmd = "cd '" + dir_.string() + "' && '" PAB_BINARY "' " + args + " >stdout.txt 2>stderr.txt";
    const int status = std::system(cmd.c_str());
    Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(dir_ / "stdout.txt"), readFile(dir_ / "stderr.txt")};
    fs::remove(dir_ / "stdout.txt");
    fs::remove(dir_ / "stderr.txt");
    return r;
  }
  // `pab run experiment options`, quiet and without figures, into a run
  // directory named after the experiment; expects every expectation met
  // (exit 0) and returns its summary.json (null if it wrote none).
  nlohmann::json passingRunSummary(const std::string& experiment, const std::string& options = "") {
    const Result r = pab("run " + experiment + " " + options + " --quiet --no-figures --out " + experiment);
    EXPECT_EQ(r.code, 0) << r.err;
    const fs::path summary = dir_ / experiment / "summary.json";
    return fs::exists(summary) ? nlohmann::json::parse(readFile(summary)) : nlohmann::json();
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // Files under the directory besides the ones the test wrote itself.
  bool nothingWritten() const { return !fs::exists(dir_ / "results") && !fs::exists(dir_ / "out"); }
  fs::path dir_;
};

}  // namespace pab_test
