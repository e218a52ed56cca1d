// UdpLink on loopback: a controller side with a fixed peer and a robot side
// that answers whoever spoke last. Loopback delivers a datagram into the
// receiver's queue before sendto returns, so the waits below only guard
// against a broken link; no assertion depends on elapsed time.

#include "hardware/udp_link.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numeric>
#include <string>
#include <vector>

#include "hardware/wire_format.hpp"

namespace pab::hardware {
namespace {

using Bytes = std::vector<std::uint8_t>;

constexpr double kWait = 1.0;       // [s] for a datagram that was sent: arrives at once on loopback
constexpr double kNoneWait = 0.01;  // [s] for one that should never come

Endpoint loopback(std::uint16_t port) { return Endpoint{"127.0.0.1", port}; }

Bytes pattern(std::size_t size, std::uint8_t first) {
  Bytes bytes(size);
  std::iota(bytes.begin(), bytes.end(), first);
  return bytes;
}

// The received datagram, or empty on timeout (asserts it was not truncated).
Bytes receiveAll(UdpLink& link, double timeout) {
  std::array<std::uint8_t, 2048> buffer{};
  const std::size_t length = link.receive(buffer, timeout);
  EXPECT_LE(length, buffer.size());
  return Bytes(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(std::min(length, buffer.size())));
}

struct LinkPair {
  UdpLink robot{0, std::nullopt};
  UdpLink controller{0, loopback(robot.localPort())};
};

TEST(UdpLink, PortZeroGetsARealPort) {
  LinkPair links;
  EXPECT_NE(links.robot.localPort(), 0);
  EXPECT_NE(links.controller.localPort(), 0);
  EXPECT_NE(links.robot.localPort(), links.controller.localPort());
}

TEST(UdpLink, RobotSideHasNoPeerUntilSpokenTo) {
  LinkPair links;
  EXPECT_TRUE(links.controller.hasPeer());
  EXPECT_FALSE(links.robot.hasPeer());
  EXPECT_FALSE(links.robot.send(pattern(8, 0)));
  EXPECT_EQ(links.robot.receive(std::span<std::uint8_t>{}, 0.0), 0u);
  EXPECT_FALSE(links.robot.hasPeer());

  ASSERT_TRUE(links.controller.send(pattern(8, 0)));
  EXPECT_EQ(receiveAll(links.robot, kWait), pattern(8, 0));
  EXPECT_TRUE(links.robot.hasPeer());
}

TEST(UdpLink, EncodedPacketsRoundTripBothWays) {
  LinkPair links;
  constexpr int kJoints = 6;
  JointCommand command;
  command.resize(kJoints);
  command.q_desired << 0.1, -0.2, 0.3, -0.4, 0.5, -0.6;
  command.tau_feedforward[2] = -0.0;
  Bytes command_packet(commandPacketBytes(kJoints));
  ASSERT_EQ(encodeCommand(command, {5, kCommandHello}, command_packet), command_packet.size());
  ASSERT_TRUE(links.controller.send(command_packet));

  const Bytes got_command = receiveAll(links.robot, kWait);
  EXPECT_EQ(got_command, command_packet);
  JointCommand decoded_command;
  decoded_command.resize(kJoints);
  CommandPacketInfo command_info;
  ASSERT_EQ(decodeCommand(got_command, kJoints, decoded_command, command_info), DecodeStatus::Ok);
  EXPECT_EQ(decoded_command.q_desired, command.q_desired);
  EXPECT_EQ(command_info.sequence, 5u);
  EXPECT_EQ(command_info.flags, kCommandHello);

  SensorData sensors;
  sensors.resize(kJoints, 3);
  sensors.time = 0.5;
  sensors.leds[1].visible = true;
  Bytes sensor_packet(sensorPacketBytes({kJoints, 3}));
  ASSERT_EQ(encodeSensors(sensors, {1, 5}, sensor_packet), sensor_packet.size());
  ASSERT_TRUE(links.robot.send(sensor_packet));  // answers the controller, who spoke

  const Bytes got_sensors = receiveAll(links.controller, kWait);
  EXPECT_EQ(got_sensors, sensor_packet);
  SensorData decoded_sensors;
  decoded_sensors.resize(kJoints, 3);
  SensorPacketInfo sensor_info;
  ASSERT_EQ(decodeSensors(got_sensors, {kJoints, 3}, decoded_sensors, sensor_info), DecodeStatus::Ok);
  EXPECT_EQ(decoded_sensors.time, 0.5);
  EXPECT_TRUE(decoded_sensors.leds[1].visible);
  EXPECT_EQ(sensor_info.acked_command, 5u);
}

TEST(UdpLink, EmptySocketTimesOutWithZero) {
  LinkPair links;
  std::array<std::uint8_t, 64> buffer{};
  EXPECT_EQ(links.controller.receive(buffer, kNoneWait), 0u);
  EXPECT_EQ(links.robot.receive(buffer, kNoneWait), 0u);
  EXPECT_EQ(links.controller.receive(buffer, 0.0), 0u);
  EXPECT_EQ(links.controller.receive(buffer, -1.0), 0u);  // negative: poll once
}

TEST(UdpLink, TruncatedDatagramReturnsItsFullLength) {
  LinkPair links;
  const Bytes big = pattern(300, 1);
  ASSERT_TRUE(links.controller.send(big));
  std::array<std::uint8_t, 10> small{};
  EXPECT_EQ(links.robot.receive(small, kWait), 300u);
  EXPECT_TRUE(std::equal(small.begin(), small.end(), big.begin()));
  EXPECT_EQ(links.robot.receive(small, kNoneWait), 0u);  // the rest of it is gone, not queued
}

TEST(UdpLink, FixedPeerIgnoresAThirdSocket) {
  LinkPair links;
  UdpLink stranger(0, loopback(links.controller.localPort()));
  ASSERT_TRUE(stranger.send(pattern(16, 100)));
  EXPECT_EQ(receiveAll(links.controller, kNoneWait), Bytes{});

  // Queued behind a stranger's datagram, the peer's one still comes through.
  ASSERT_TRUE(stranger.send(pattern(16, 100)));
  ASSERT_TRUE(links.controller.send(pattern(4, 0)));  // so the robot side may answer
  ASSERT_EQ(receiveAll(links.robot, kWait), pattern(4, 0));
  ASSERT_TRUE(links.robot.send(pattern(16, 7)));
  EXPECT_EQ(receiveAll(links.controller, kWait), pattern(16, 7));
}

TEST(UdpLink, RobotSideAnswersTheLastSender) {
  LinkPair links;
  UdpLink other(0, loopback(links.robot.localPort()));
  ASSERT_TRUE(links.controller.send(pattern(4, 0)));
  ASSERT_EQ(receiveAll(links.robot, kWait), pattern(4, 0));
  ASSERT_TRUE(other.send(pattern(4, 50)));
  ASSERT_EQ(receiveAll(links.robot, kWait), pattern(4, 50));
  ASSERT_TRUE(links.robot.send(pattern(5, 9)));
  EXPECT_EQ(receiveAll(other, kWait), pattern(5, 9));
  EXPECT_EQ(receiveAll(links.controller, kNoneWait), Bytes{});
}

TEST(UdpLink, DrainCountsQueuedDatagrams) {
  LinkPair links;
  UdpLink stranger(0, loopback(links.robot.localPort()));
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(links.controller.send(pattern(40, static_cast<std::uint8_t>(i))));
  ASSERT_TRUE(stranger.send(pattern(2000, 0)));
  EXPECT_EQ(links.robot.drain(), 4);
  EXPECT_EQ(links.robot.drain(), 0);
  EXPECT_EQ(links.controller.drain(), 0);
  EXPECT_EQ(receiveAll(links.robot, kNoneWait), Bytes{});
}

TEST(UdpLink, LocalhostNameResolves) {
  UdpLink robot(0, std::nullopt);
  UdpLink controller(0, Endpoint{"localhost", robot.localPort()});
  ASSERT_TRUE(controller.send(pattern(3, 0)));
  EXPECT_EQ(receiveAll(robot, kWait), pattern(3, 0));
}

TEST(UdpLink, BindingABoundPortThrowsNamingIt) {
  UdpLink first(0, std::nullopt);
  const std::string port = std::to_string(first.localPort());
  try {
    UdpLink second(first.localPort(), std::nullopt);
    FAIL() << "bound port " << port << " twice";
  } catch (const LinkError& error) {
    EXPECT_NE(std::string(error.what()).find(port), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("in use"), std::string::npos) << error.what();
  }
}

TEST(UdpLink, UnresolvableHostThrowsNamingIt) {
  // .invalid is reserved never to resolve (RFC 2606).
  const std::string host = "pab-no-such-robot.invalid";
  try {
    UdpLink link(0, Endpoint{host, 9});
    FAIL() << host << " resolved";
  } catch (const LinkError& error) {
    EXPECT_NE(std::string(error.what()).find(host), std::string::npos) << error.what();
  }
}

TEST(UdpLink, PeerPortZeroThrows) { EXPECT_THROW(UdpLink(0, loopback(0)), LinkError); }

}  // namespace
}  // namespace pab::hardware
