// `pab model` as a user runs it: the built binary (PAB_BINARY), its stdout,
// stderr and exit status.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

#include "bad_urdfs.hpp"

namespace {

struct CommandRun {
  int status = -1;
  std::string out, err;
};

CommandRun runPab(const std::string& arguments) {
  const auto dir = std::filesystem::temp_directory_path();
  // One file per process: ctest -j runs these cases as concurrent processes.
  const std::string errPath = (dir / ("pab_model_command_stderr." + std::to_string(::getpid()) + ".txt")).string();
  const std::string command = std::string(PAB_BINARY) + " " + arguments + " 2>" + errPath;
  CommandRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;  // -1: killed by a signal (a crash)
  std::ifstream err(errPath);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  std::filesystem::remove(errPath);
  return run;
}

TEST(ModelCommand, DescribesMercury) {
  const CommandRun run = runPab("model " PAB_SOURCE_DIR "/robots/mercury/mercury.urdf");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("total mass 20.2752 kg"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("nq 13, nv 12"), std::string::npos);
  EXPECT_NE(run.out.find("r_knee: revolute, axis (0, 1, 0)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("limits [0, 2] rad"), std::string::npos);
  EXPECT_NE(run.out.find("r_foot: on r_shank at (0, 0, -0.47)"), std::string::npos);
  EXPECT_NE(run.out.find("CoM at q0"), std::string::npos);
  EXPECT_EQ(run.err, "");
}

TEST(ModelCommand, MissingFileExitsTwoWithOneLine) {
  const CommandRun run = runPab("model /nonexistent/robot.urdf");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, "pab: /nonexistent/robot.urdf: cannot open the URDF file\n");
}

TEST(ModelCommand, EveryBadUrdfExitsTwoWithOneLineAndNoOutput) {
  for (const auto& bad : pab::model::testing::badUrdfs()) {
    const std::string path =
        (std::filesystem::temp_directory_path() / ("pab_model_cmd_" + bad.name + ".urdf")).string();
    { std::ofstream(path) << bad.text; }
    const CommandRun run = runPab("model " + path);
    std::filesystem::remove(path);
    EXPECT_EQ(run.status, 2) << bad.name;
    EXPECT_EQ(run.out, "") << bad.name;
    EXPECT_EQ(run.err.rfind("pab: " + path + ":", 0), 0u) << bad.name << ": " << run.err;
    EXPECT_NE(run.err.find(bad.expected), std::string::npos) << bad.name << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << bad.name << ": " << run.err;
  }
}

}  // namespace
