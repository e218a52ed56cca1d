// Backend hardware as a user runs it: `pab bridge` (the simulated robot behind
// the UDP protocol) in one process, `pab run` of a backend-hardware
// experiment in another, from an empty directory outside the repository.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hardware/udp_link.hpp"
#include "hardware/wire_format.hpp"
#include "pab_fixture.hpp"

using namespace pab_test;

namespace {

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i].rfind(name, 0) == 0) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// `pab bridge` in the background: its pid, and the port from its first line.
struct Bridge {
  pid_t pid = -1;
  int port = 0;
  fs::path err;
  int wait() {
    int status = 0;
    waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~Bridge() {
    if (pid > 0) {
      kill(pid, SIGCONT);
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
};

class HardwareCommand : public PabCommand {
 protected:
  // Starts `pab bridge args --port 0` and reads the port it bound.
  void startBridge(Bridge& bridge, const std::string& args) {
    int pipe_fds[2];
    ASSERT_EQ(pipe(pipe_fds), 0);
    bridge.err = dir_ / "bridge.stderr";
    const std::string cmd = "cd '" + dir_.string() + "' && exec '" PAB_BINARY "' bridge " + args +
                            " --port 0 2>'" + bridge.err.string() + "'";
    bridge.pid = fork();
    ASSERT_GE(bridge.pid, 0);
    if (bridge.pid == 0) {
      dup2(pipe_fds[1], STDOUT_FILENO);
      close(pipe_fds[0]);
      close(pipe_fds[1]);
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(pipe_fds[1]);
    FILE* out = fdopen(pipe_fds[0], "r");
    char line[512] = "";
    ASSERT_NE(std::fgets(line, sizeof(line), out), nullptr) << readFile(bridge.err);
    std::fclose(out);
    const std::string text(line);
    const auto at = text.find("UDP port ");
    ASSERT_NE(at, std::string::npos) << text;
    bridge.port = std::stoi(text.substr(at + 9));
    ASSERT_GT(bridge.port, 0);
  }
  // 30 steps of mercury-hardware into hw/ through `pab bridge bridge_args`
  // (with `run_sets`, "--set K=V ..."), both ending well; the bridge's stderr.
  std::string runThirtyStepsThroughTheBridge(const std::string& bridge_args, const std::string& run_sets = "") {
    Bridge bridge;
    startBridge(bridge, bridge_args);
    const auto hw = pab("run mercury-hardware --no-figures -q --out hw --set steps=30 --set expect.min_steps=30 " +
                        run_sets + " --set hardware.port=" + std::to_string(bridge.port));
    EXPECT_EQ(hw.code, 0) << hw.err;
    EXPECT_EQ(bridge.wait(), 0) << readFile(bridge.err);
    return readFile(bridge.err);
  }
};

// The claim of backend hardware: the controller over the link is the
// controller on the simulator. Lockstep through the bridge, the planner makes
// exactly the steps backend sim makes for the same robot and seed (the
// doubles cross the wire bit for bit).
TEST_F(HardwareCommand, RunThroughTheBridgeEqualsTheSimRun) {
  // Both robots are pushed at the release (sim.release_push): the bridge's
  // simulated robot as seed 0 of backend sim.
  const std::string push = " --set sim.release_push.impulse=1.5";
  const std::string bridge_err = runThirtyStepsThroughTheBridge("mercury-hardware" + push);
  ASSERT_FALSE(HasFailure());
  EXPECT_NE(bridge_err.find("said goodbye"), std::string::npos) << bridge_err;

  // case2: the same estimator, Eq. 31 and planner, on backend sim. Its own
  // expectations are for 100 steps; only its log matters here.
  (void)pab("run case2 --no-figures -q --out sim --set steps=30" + push);
  const auto a = readCsv(dir_ / "hw" / "log.csv"), b = readCsv(dir_ / "sim" / "log.csv");
  ASSERT_EQ(a.size(), 31u);
  ASSERT_EQ(b.size(), 31u);
  for (const char* name : {"t [s]", "swing", "planned_x", "planned_y", "com_vy", "beyond_reach"}) {
    const std::string sim_name = std::string(name) == "com_vy" ? "est_com_vy" : name;  // sim logs truth as com_vy
    const std::size_t ia = column(a[0], name), ib = column(b[0], sim_name);
    for (std::size_t r = 1; r < a.size(); ++r) EXPECT_EQ(a[r][ia], b[r][ib]) << name << " step " << r;
  }
  const auto summary = nlohmann::json::parse(readFile(dir_ / "hw" / "summary.json"));
  const auto& m = summary["metrics"];
  EXPECT_EQ(m["link_lost"], 0.0);
  EXPECT_EQ(m["link_packets_undecodable"], 0.0);
  EXPECT_EQ(m["link_packets_received"], m["link_packets_sent"]);  // one answer per command
  EXPECT_EQ(m["link_packets_unacknowledged"], 0.0);                // each answer acknowledges the last command
  EXPECT_EQ(m["link_robot_time_origin"], 0.0);  // the emulator's clock starts at its first packet
  EXPECT_GT(m["tick_median_us"].get<double>(), 0.0);
}

// A bridge started 100 s before `pab run` (its clock reads 100 s at the
// first packet): the run counts from there, so the startup is whole and it
// walks its 30 steps (with the clock taken as absolute it ended at once,
// 0 steps), and summary.json records the origin. Not bit for bit the
// offset-free run: t + 100 - 100 rounds the robot's times to 1.4e-14 s, and
// the closed loop amplifies that (a tick's difference in the estimator or a
// phase switch) over a run, so only the first steps are compared.
TEST_F(HardwareCommand, BridgeClockStartingAt100sGivesTheSameStart) {
  runThirtyStepsThroughTheBridge("mercury-hardware --clock-offset 100", "--set hardware.skip_steps=4");
  ASSERT_FALSE(HasFailure());
  // Its landings bin after its own hardware.skip_steps (sim.skip_steps is 10).
  const auto landing = pab("analyze landing hw --json");
  ASSERT_EQ(landing.code, 0) << landing.err;
  EXPECT_EQ(nlohmann::json::parse(landing.out)["skip_steps"], 4) << landing.out;
  (void)pab("run case2 --no-figures -q --out sim --set steps=30");
  const auto a = readCsv(dir_ / "hw" / "log.csv"), b = readCsv(dir_ / "sim" / "log.csv");
  ASSERT_EQ(a.size(), 31u);
  ASSERT_EQ(b.size(), 31u);
  const std::size_t ta = column(a[0], "t [s]"), tb = column(b[0], "t [s]");
  EXPECT_GT(std::stod(a[1][ta]), 4.5);  // the first touch-down follows the whole startup (release_time 4.5 s)
  for (std::size_t r = 1; r <= 3; ++r) {
    EXPECT_NEAR(std::stod(a[r][ta]), std::stod(b[r][tb]), 1.0 / 1500.0 + 1e-9) << "step " << r;  // a tick
    for (const char* name : {"planned_x", "planned_y"})
      EXPECT_NEAR(std::stod(a[r][column(a[0], name)]), std::stod(b[r][column(b[0], name)]), 1e-3)
          << name << " step " << r;
  }
  const auto m = nlohmann::json::parse(readFile(dir_ / "hw" / "summary.json"))["metrics"];
  EXPECT_EQ(m["link_robot_time_origin"], 100.0);
  EXPECT_EQ(m["min_steps_completed"], 30.0);
}

// One sensor packet lost (the bridge does not send its 3000th): the run
// resends that command, the bridge answers it again without applying it,
// and the run goes on exactly as the clean one.
TEST_F(HardwareCommand, OneLostSensorPacketDoesNotEndTheRun) {
  const std::string push = " --set sim.release_push.impulse=1.5";
  const std::string bridge_err = runThirtyStepsThroughTheBridge("mercury-hardware --drop-reply 3000" + push);
  ASSERT_FALSE(HasFailure());
  EXPECT_NE(bridge_err.find(" repeated commands answered again, 1 replies dropped"), std::string::npos) << bridge_err;
  (void)pab("run case2 --no-figures -q --out sim --set steps=30" + push);
  const auto a = readCsv(dir_ / "hw" / "log.csv"), b = readCsv(dir_ / "sim" / "log.csv");
  ASSERT_EQ(a.size(), 31u);
  ASSERT_EQ(b.size(), 31u);
  for (const char* name : {"t [s]", "planned_x", "planned_y"}) {
    const std::size_t ia = column(a[0], name), ib = column(b[0], name);
    for (std::size_t r = 1; r < a.size(); ++r) EXPECT_EQ(a[r][ia], b[r][ib]) << name << " step " << r;
  }
  const auto m = nlohmann::json::parse(readFile(dir_ / "hw" / "summary.json"))["metrics"];
  EXPECT_EQ(m["link_lost"], 0.0);
  // At least the lost one; the emulator is not real-time, and a tick it takes
  // longer than 3 control periods to simulate is resent too (answered again, skipped as stale).
  EXPECT_GE(m["link_packets_resent"].get<double>(), 1.0);
  EXPECT_EQ(m["link_packets_received"], m["link_packets_sent"]);
}

// A robot that freezes mid-run (SIGSTOP: no packets, no error) trips the
// controller's watchdog: the run ends as link lost, and says so.
TEST_F(HardwareCommand, FrozenRobotEndsTheRunAsLinkLost) {
  Bridge bridge;
  startBridge(bridge, "mercury-hardware");
  std::thread freezer([&] {
    // Wait until the run is under way (the bridge has applied commands).
    for (int i = 0; i < 600; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (fs::exists(dir_ / "hw" / "log.csv") && !readCsv(dir_ / "hw" / "log.csv").empty()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(bridge.pid, SIGSTOP);
  });
  const auto hw = pab("run mercury-hardware --no-figures -q --out hw --set hardware.port=" + std::to_string(bridge.port));
  freezer.join();
  EXPECT_EQ(hw.code, 1) << hw.err;  // the run failed: the link was lost
  EXPECT_NE(hw.err.find("sent no sensor packet for"), std::string::npos) << hw.err;
  const auto summary = nlohmann::json::parse(readFile(dir_ / "hw" / "summary.json"));
  EXPECT_EQ(summary["metrics"]["link_lost"], 1.0);
  EXPECT_GT(summary["metrics"]["link_lost_time"].get<double>(), 0.0);
  EXPECT_LT(summary["metrics"]["min_steps_completed"].get<double>(), 100.0);
}

// A run the lost link cut short is not complete, even with no expectation
// left to fail: run.json says failed and why, summary.json complete: false,
// the exit status is 1 and the terminal gives the reason.
TEST_F(HardwareCommand, RunCutShortByALostLinkIsRecordedAsFailed) {
  Bridge bridge;
  startBridge(bridge, "mercury-hardware");
  std::thread freezer([&] {
    for (int i = 0; i < 600; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (fs::exists(dir_ / "hw" / "log.csv") && readCsv(dir_ / "hw" / "log.csv").size() > 2) break;
    }
    kill(bridge.pid, SIGSTOP);
  });
  const auto hw = pab("run mercury-hardware --no-figures -q --out hw --set expect.min_steps=~ --set hardware.port=" +
                      std::to_string(bridge.port));
  freezer.join();
  EXPECT_EQ(hw.code, 1) << hw.err;
  EXPECT_NE(hw.err.find("pab: the run failed: link lost at t = "), std::string::npos) << hw.err;
  const auto summary = nlohmann::json::parse(readFile(dir_ / "hw" / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["passed"], false);
  EXPECT_TRUE(summary["expectations"].empty());
  const auto record = nlohmann::json::parse(readFile(dir_ / "hw" / "run.json"));
  EXPECT_EQ(record["status"], "failed");
  EXPECT_EQ(record["exit_code"], 1);
  EXPECT_NE(record["message"].get<std::string>().find("sent no sensor packet for"), std::string::npos) << record;
}

// A run that fails by an exception after the robot answered (here recording
// its inputs past a 10 KiB file limit, as on a full disk) still says goodbye,
// so the robot goes to its safe state at once instead of at its watchdog.
TEST_F(HardwareCommand, RunEndedByAFailedWriteStillSaysGoodbye) {
  Bridge bridge;
  startBridge(bridge, "mercury-hardware");
  // ulimit -f counts 512-byte blocks in sh; SIGXFSZ ignored, so the write fails with EFBIG.
  const std::string cmd = "cd '" + dir_.string() + "' && trap '' XFSZ && ulimit -f 20 && '" PAB_BINARY
                          "' run mercury-hardware --no-figures -q --out hw --set hardware.port=" +
                          std::to_string(bridge.port) + " 2>hw.stderr";
  const int status = std::system(cmd.c_str());
  const std::string err = readFile(dir_ / "hw.stderr");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << err;
  EXPECT_NE(err.find("hardware: the robot answered"), std::string::npos) << err;
  EXPECT_NE(err.find("robot.yaml: File too large"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "hw"));  // no half-made run directory
  EXPECT_EQ(bridge.wait(), 0) << readFile(bridge.err);
  EXPECT_NE(readFile(bridge.err).find("said goodbye after 0 ticks"), std::string::npos) << readFile(bridge.err);
}

// SIGTERM during a run (a harness's kill, timeout) stops it as Ctrl-C does:
// the backend unwinds and says goodbye, run.json says interrupted, exit 130.
// It ended pab outright before: no goodbye (the bridge's watchdog fired),
// run.json left "running", no summary.json.
TEST_F(HardwareCommand, SigtermDuringARunSaysGoodbyeAndRecordsItInterrupted) {
  Bridge bridge;
  startBridge(bridge, "mercury-hardware");
  // run.json exists once the robot answered and the run started.
  const int status =
      startAndSignal(dir_, {"run", "mercury-hardware", "--no-figures", "-q", "--out", "hw", "--set",
                            "hardware.port=" + std::to_string(bridge.port)},
                     dir_ / "hw" / "run.json", SIGTERM);
  const std::string printed = readFile(dir_ / "out.txt");
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 130) << printed;
  EXPECT_EQ(bridge.wait(), 0) << readFile(bridge.err);
  EXPECT_NE(readFile(bridge.err).find("said goodbye"), std::string::npos) << readFile(bridge.err);
  const auto record = nlohmann::json::parse(readFile(dir_ / "hw" / "run.json"));
  EXPECT_EQ(record["status"], "interrupted");
  EXPECT_EQ(record["exit_code"], 130);
  EXPECT_EQ(record["message"], "interrupted (SIGTERM); log.csv holds the steps done");
  const auto summary = nlohmann::json::parse(readFile(dir_ / "hw" / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
}

// Nobody answers (a silent socket): the run gives up after connect_timeout,
// says where it looked and what would answer, and writes nothing.
TEST_F(HardwareCommand, SilentRobotFailsBeforeAnythingIsWritten) {
  pab::hardware::UdpLink silent(0, std::nullopt);
  const auto r = pab("run mercury-hardware --out hw --set hardware.connect_timeout=0.3 --set hardware.port=" +
                     std::to_string(silent.localPort()));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no sensor packet from the robot at 127.0.0.1:" + std::to_string(silent.localPort())),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("pab bridge"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "hw"));
  EXPECT_FALSE(fs::exists(dir_ / "results"));
  EXPECT_GT(silent.drain(), 0);  // it did say hello
}

// A robot that never answers is exit 1 for run and compare alike, and each
// command's help says what its exit 1 means.
TEST_F(HardwareCommand, HelpSaysAFailedConnectionExitsOne) {
  pab::hardware::UdpLink silent(0, std::nullopt);
  write("hw.yaml", "extends: mercury-hardware\nhardware:\n  connect_timeout: 0.3\n  port: " +
                       std::to_string(silent.localPort()) + "\n");
  EXPECT_EQ(pab("compare hw.yaml --no-figures -q --out c").code, 1);
  EXPECT_FALSE(fs::exists(dir_ / "c"));
  const auto compare_help = pab("compare --help").out;
  EXPECT_NE(compare_help.find("1 an experiment named here could not run (its backend failed to start"),
            std::string::npos) << compare_help;
  const auto run_help = pab("run --help").out;
  EXPECT_NE(run_help.find("or could not start (no robot answered, or hardware.local_port is in use)"), std::string::npos) << run_help;
  EXPECT_NE(run_help.find("the run failed (a lost link, a failed write"), std::string::npos) << run_help;
}

// The bridge's watchdog: a controller that says hello and then goes silent
// ends the session (exit 1), after the bridge answered with a well-formed
// sensor packet of the robot's shape.
TEST_F(HardwareCommand, BridgeEndsASessionWhoseControllerGoesSilent) {
  Bridge bridge;
  startBridge(bridge, "mercury-hardware --idle-timeout 0.3");
  pab::hardware::UdpLink controller(0, pab::hardware::Endpoint{"127.0.0.1", static_cast<std::uint16_t>(bridge.port)});
  pab::JointCommand hello;
  hello.resize(6);
  std::vector<std::uint8_t> out(pab::hardware::commandPacketBytes(6));
  ASSERT_GT(pab::hardware::encodeCommand(hello, {0, pab::hardware::kCommandHello}, out), 0u);
  ASSERT_TRUE(controller.send(out));
  const pab::hardware::PacketShape shape{6, 13};  // Mercury: 6 actuated joints, 13 LEDs (facts)
  std::vector<std::uint8_t> in(pab::hardware::sensorPacketBytes(shape));
  ASSERT_EQ(controller.receive(in, 5.0), in.size());
  pab::SensorData sensors;
  sensors.resize(6, 13);
  pab::hardware::SensorPacketInfo info;
  ASSERT_EQ(pab::hardware::decodeSensors(in, shape, sensors, info), pab::hardware::DecodeStatus::Ok);
  EXPECT_EQ(sensors.time, 0.0);
  EXPECT_NEAR(sensors.imu.linear_acceleration.norm(), 9.81, 0.1);  // hanging still: the IMU feels gravity
  EXPECT_EQ(bridge.wait(), 1);
  EXPECT_NE(readFile(bridge.err).find("went silent (watchdog) after 0 ticks"), std::string::npos)
      << readFile(bridge.err);
}

// A controller speaking the protocol by hand to the bridge on `port`
// (Mercury's packet shape: 6 actuated joints, 13 LEDs).
struct RawController {
  explicit RawController(int port)
      : link(0, pab::hardware::Endpoint{"127.0.0.1", static_cast<std::uint16_t>(port)}),
        out(pab::hardware::commandPacketBytes(6)),
        in(pab::hardware::sensorPacketBytes({6, 13}) + 1) {
    command.resize(6);
  }
  bool send(std::uint32_t sequence, std::uint8_t flags) {
    return pab::hardware::encodeCommand(command, {sequence, flags}, out) > 0 && link.send(out);
  }
  // Sends, and whether an answer came within `timeout`.
  bool exchange(std::uint32_t sequence, std::uint8_t flags, double timeout = 2.0) {
    return send(sequence, flags) && link.receive(in, timeout) > 0;
  }
  pab::hardware::UdpLink link;
  pab::JointCommand command;
  std::vector<std::uint8_t> out, in;
};

// Once commands flow, the bridge's watchdog is its session timeout (0.2 s,
// hardware/README.md), not the 5 s it waits for a controller's first command.
TEST_F(HardwareCommand, BridgeEndsARunningSessionWithinItsSessionTimeout) {
  Bridge bridge;
  startBridge(bridge, "mercury-hardware");
  RawController controller(bridge.port);
  ASSERT_TRUE(controller.exchange(0, pab::hardware::kCommandHello, 5.0));
  // From the send: the bridge's silence counts from the command, before its tick.
  const auto silent_since = std::chrono::steady_clock::now();
  ASSERT_TRUE(controller.exchange(1, 0, 5.0));
  EXPECT_EQ(bridge.wait(), 1);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - silent_since).count();
  EXPECT_GE(waited, 0.15);
  EXPECT_LT(waited, 2.0);
  EXPECT_NE(readFile(bridge.err).find("went silent (watchdog) after 1 ticks"), std::string::npos)
      << readFile(bridge.err);
}

// A local port in use is named by its key (exit 1: the port is busy now, the
// input is not wrong), and nothing is written.
TEST_F(HardwareCommand, LocalPortInUseNamesTheKey) {
  pab::hardware::UdpLink holder(0, std::nullopt);
  const std::string port = std::to_string(holder.localPort());
  const auto r = pab("run mercury-hardware --out hw --set hardware.local_port=" + port);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("hardware.local_port = " + port + ": cannot bind UDP port " + port), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "hw"));
}

// A hello starts a new session (hardware/README.md rule 3): a controller
// that connects again counts its commands from 1, and the bridge applies
// them instead of dropping them as older than the last session's.
TEST_F(HardwareCommand, HelloStartsANewSessionWhoseCommandsCountFromOne) {
  Bridge bridge;
  startBridge(bridge, "mercury-hardware");
  RawController controller(bridge.port);
  ASSERT_TRUE(controller.exchange(0, pab::hardware::kCommandHello));
  for (std::uint32_t k = 1; k <= 5; ++k) ASSERT_TRUE(controller.exchange(k, 0)) << k;
  ASSERT_TRUE(controller.exchange(0, pab::hardware::kCommandHello));
  EXPECT_TRUE(controller.exchange(1, 0));  // a new session's first command, not a stale one
  EXPECT_TRUE(controller.exchange(2, 0));
  ASSERT_TRUE(controller.send(3, pab::hardware::kCommandGoodbye));
  EXPECT_EQ(bridge.wait(), 0) << readFile(bridge.err);
  EXPECT_NE(readFile(bridge.err).find("after 7 ticks"), std::string::npos) << readFile(bridge.err);
}

// What backend hardware cannot do is refused at the key, before connecting.
TEST_F(HardwareCommand, BadHardwareExperimentsExitTwoAtTheKey) {
  struct Case {
    const char* set;
    const char* says;
  };
  for (const Case& c : {Case{"hardware.estimator=oracle", "no ground truth"},
                        Case{"seeds=3", "seeds must be 1"},
                        Case{"expect.max_lateral_velocity=0.1", "cannot check expect.max_lateral_velocity"},
                        Case{"hardware.port=70000", "hardware.port"},
                        Case{"hardware.host=no.such.host.invalid", "hardware.host: cannot resolve peer host 'no.such.host.invalid'"},
                        Case{"hardware.timeout=0.0001", "hardware.timeout = 1e-04 s must be longer than one control period (1 / timing.control_rate = 0.0006666666666666666 s)"}}) {
    const auto r = pab(std::string("run mercury-hardware --out hw --set ") + c.set);
    EXPECT_EQ(r.code, 2) << c.set;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.set << ": " << r.err;
    EXPECT_NE(r.err.find("--set"), std::string::npos) << c.set << ": " << r.err;  // points at the override
    EXPECT_FALSE(fs::exists(dir_ / "hw")) << c.set;
  }
  const auto help = pab("bridge --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("lockstep"), std::string::npos) << help.out;
  // The host is looked up before a run connects, not wherever the experiment
  // is read: a hardware experiment whose robot's name does not resolve here
  // (a run directory read offline) still shows.
  const auto offline = pab("show mercury-hardware --set hardware.host=robot.invalid");
  EXPECT_EQ(offline.code, 0) << offline.err;
  EXPECT_NE(offline.out.find("  host: robot.invalid  #"), std::string::npos) << offline.out;
}

}  // namespace
