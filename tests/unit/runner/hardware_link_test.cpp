// HardwareLink against a scripted robot (scripted_robot.hpp): which sensor
// packets it uses and which it skips, the robot clock's origin, resending a
// command whose answer was lost, the watchdog and its message, goodbye.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "backends/hardware_link.hpp"
#include "scripted_robot.hpp"

namespace pab::runner {
namespace {

using test::ScriptedRobot;
constexpr double kTick = 1.0 / 1500.0;  // s, ScriptedRobot::params' control period

// Connected, the first packet (robot time 100 s) read and command 1 sent.
struct Commanded {
  ScriptedRobot robot;
  HardwareLink link;
  SensorData sensors;
  explicit Commanded(double timeout = 0.1) : link(robot.params(timeout), ScriptedRobot::kShape) {
    EXPECT_TRUE(robot.connect(link, 100.0));
    sensors = link.makeSensorData();
    link.read(sensors);
    JointCommand command;
    command.resize(ScriptedRobot::kShape.joints);
    link.write(command);
    hardware::CommandPacketInfo info;
    EXPECT_TRUE(robot.receive(info));
    EXPECT_EQ(info.sequence, 1u);
  }
};

// The robot's clock starts when its side does (hardware/README.md): the
// controller's starts at the first sensor packet of the session.
TEST(HardwareLink, TimeCountsFromTheFirstSensorPacket) {
  ScriptedRobot robot;
  HardwareLink link(robot.params(), ScriptedRobot::kShape);
  ASSERT_TRUE(robot.connect(link, 100.0));
  SensorData sensors = link.makeSensorData();
  link.read(sensors);
  EXPECT_EQ(sensors.time, 0.0);
  EXPECT_EQ(link.stats().time_origin, 100.0);
  JointCommand command;
  command.resize(ScriptedRobot::kShape.joints);
  link.write(command);
  robot.send(2, 1, 100.5, 100.25);
  link.read(sensors);
  EXPECT_EQ(sensors.time, 0.5);
  EXPECT_EQ(sensors.mocap_time, 0.25);  // the MoCap stamp is on the robot's clock too
}

// A repeated hello answered with a later robot time: after the first command
// only the packet acknowledging it is used, not the second hello answer.
TEST(HardwareLink, AnswerToAnEarlierCommandIsSkipped) {
  ScriptedRobot robot;
  HardwareLink link(robot.params(), ScriptedRobot::kShape);
  ASSERT_TRUE(robot.connect(link, 100.0, 2));  // two answers: 100 s and 100 s + 1 us, acked 0
  SensorData sensors = link.makeSensorData();
  link.read(sensors);
  JointCommand command;
  command.resize(ScriptedRobot::kShape.joints);
  link.write(command);
  robot.send(3, 1, 100.0 + kTick);
  link.read(sensors);
  EXPECT_EQ(sensors.time, (100.0 + kTick) - 100.0);
  EXPECT_EQ(link.stats().unacknowledged, 1u);
  EXPECT_EQ(link.stats().received, 2u);
}

TEST(HardwareLink, OldSequenceIsSkipped) {
  Commanded c;
  c.robot.send(1, 1, 100.001);  // sequence 1 was used already; time and ack would pass
  c.robot.send(2, 1, 100.002);
  c.link.read(c.sensors);
  EXPECT_EQ(c.sensors.time, 100.002 - 100.0);
  EXPECT_EQ(c.link.stats().stale, 1u);
}

TEST(HardwareLink, RepeatedRobotTimeIsSkipped) {
  Commanded c;
  c.robot.send(2, 1, 100.0);  // no later than the packet used; sequence and ack would pass
  c.robot.send(3, 1, 100.002);
  c.link.read(c.sensors);
  EXPECT_EQ(c.sensors.time, 100.002 - 100.0);
  EXPECT_EQ(c.link.stats().stale, 1u);
}

TEST(HardwareLink, DuplicatePacketIsSkipped) {
  Commanded c;
  c.robot.send(2, 1, 100.001);
  c.robot.send(2, 1, 100.001);
  c.link.read(c.sensors);
  JointCommand command;
  command.resize(ScriptedRobot::kShape.joints);
  c.link.write(command);
  c.robot.send(3, 2, 100.002);
  c.link.read(c.sensors);
  EXPECT_EQ(c.sensors.time, 100.002 - 100.0);
  EXPECT_EQ(c.link.stats().stale, 1u);
  EXPECT_EQ(c.link.stats().received, 3u);
}

TEST(HardwareLink, UndecodablePacketIsCountedAndSkipped) {
  Commanded c;
  c.robot.send(2, 1, 100.001, -1.0, true);
  c.robot.send(3, 1, 100.002);
  c.link.read(c.sensors);
  EXPECT_EQ(c.sensors.time, 100.002 - 100.0);
  EXPECT_EQ(c.link.stats().undecodable, 1u);
  EXPECT_EQ(c.link.stats().last_error, hardware::DecodeStatus::BadChecksum);
}

// The answer to command 1 is lost: after resend_periods (3) ticks the link
// sends command 1 again, same sequence, and uses the robot's answer to it.
TEST(HardwareLink, LostAnswerIsRecoveredByResendingTheCommand) {
  Commanded c;
  std::thread robot([&] {
    hardware::CommandPacketInfo info;
    if (c.robot.receive(info) && info.sequence == 1) c.robot.send(2, 1, 100.001);
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NO_THROW(c.link.read(c.sensors));
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  robot.join();
  EXPECT_EQ(c.sensors.time, 100.001 - 100.0);
  // At least one: a loaded host can wake the robot thread past a second resend.
  EXPECT_GE(c.link.stats().resent, 1u);
  EXPECT_GE(waited, 3 * kTick);
  EXPECT_LT(waited, 0.1);  // inside the watchdog: the read was not given up
}

// A silent robot: the read ends after `timeout`, not before nor much after,
// the command resent every 3 ticks meanwhile.
TEST(HardwareLink, SilentRobotEndsTheReadAtTheTimeout) {
  Commanded c(0.05);
  const auto start = std::chrono::steady_clock::now();
  try {
    c.link.read(c.sensors);
    ADD_FAILURE() << "no LinkLost";
  } catch (const LinkLost& e) {
    EXPECT_NE(std::string(e.what()).find("sent no sensor packet for 0.05 s (watchdog)"), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("did not decode"), std::string::npos) << e.what();
  }
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(waited, 0.05);
  EXPECT_LT(waited, 0.5);
  int resends = 0;
  hardware::CommandPacketInfo info;
  while (c.robot.receive(info, 0.0)) {
    EXPECT_EQ(info.sequence, 1u);
    ++resends;
  }
  EXPECT_EQ(static_cast<std::uint64_t>(resends), c.link.stats().resent);
  EXPECT_GE(resends, 3);  // 0.05 s / (3 ticks = 2 ms) is 25; a loaded machine wakes late
}

// Packets kept coming but failed their checksum: the watchdog says so.
TEST(HardwareLink, WatchdogNamesPacketsThatDidNotDecode) {
  Commanded c(0.05);
  c.robot.send(2, 1, 100.001, -1.0, true);
  c.robot.send(3, 1, 100.002, -1.0, true);
  try {
    c.link.read(c.sensors);
    ADD_FAILURE() << "no LinkLost";
  } catch (const LinkLost& e) {
    EXPECT_NE(std::string(e.what()).find("(watchdog): 2 packet(s) came but did not decode (checksum mismatch"),
              std::string::npos)
        << e.what();
  }
}

// Packets kept coming but acknowledged an older command (a bridge that does
// not fill acked_command): the watchdog says so, not "sent no sensor packet"
// alone.
TEST(HardwareLink, WatchdogNamesPacketsThatAcknowledgedAnOlderCommand) {
  Commanded c(0.05);
  c.robot.send(2, 0, 100.001);  // the last command sent is 1
  c.robot.send(3, 0, 100.002);
  try {
    c.link.read(c.sensors);
    ADD_FAILURE() << "no LinkLost";
  } catch (const LinkLost& e) {
    EXPECT_NE(std::string(e.what()).find("(watchdog); 2 packet(s) came acknowledging an older command than the last "
                                         "sent (acked_command"),
              std::string::npos)
        << e.what();
  }
}

TEST(HardwareLink, GoodbyeIsSentThreeTimes) {
  ScriptedRobot robot;
  HardwareLink link(robot.params(), ScriptedRobot::kShape);
  ASSERT_TRUE(robot.connect(link, 0.0));
  link.goodbye();
  link.goodbye();  // once per connection
  int goodbyes = 0;
  hardware::CommandPacketInfo info;
  while (robot.receive(info, 0.05)) goodbyes += (info.flags & hardware::kCommandGoodbye) ? 1 : 0;
  EXPECT_EQ(goodbyes, 3);
}

// 255.255.255.255 without SO_BROADCAST: every hello is refused by the
// socket, which the message says instead of asking whether a bridge runs.
TEST(HardwareLink, RefusedSendsAreNamed) {
  HardwareLinkParams p;
  p.robot = {"255.255.255.255", 7700};
  p.connect_timeout = 0.2;
  p.hello_period = 0.1;
  HardwareLink link(p, ScriptedRobot::kShape);
  try {
    link.connect();
    ADD_FAILURE() << "no LinkLost";
  } catch (const LinkLost& e) {
    // The errno's text depends on the host's routes (Permission denied, or
    // Network is unreachable where there is no broadcast route).
    EXPECT_NE(std::string(e.what()).find("datagram(s) to the robot could not be sent ("), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("is its bridge running"), std::string::npos) << e.what();
  }
  EXPECT_GE(link.stats().send_failures, 2u);  // one hello per hello_period
}

TEST(HardwareLink, BusyLocalPortNamesTheKey) {
  hardware::UdpLink holder(0, std::nullopt);
  HardwareLinkParams p;
  p.robot = {"127.0.0.1", 7700};
  p.local_port = holder.localPort();
  const std::string port = std::to_string(holder.localPort());
  try {
    HardwareLink link(p, ScriptedRobot::kShape);
    ADD_FAILURE() << "bound a port in use";
  } catch (const hardware::BindError& e) {
    EXPECT_EQ(std::string(e.what()), "hardware.local_port = " + port + ": cannot bind UDP port " + port +
                                         ": Address already in use");
  }
}

}  // namespace
}  // namespace pab::runner
