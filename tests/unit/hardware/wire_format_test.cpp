// The wire format: bit-identical round trips, the byte layout against packets
// built by hand (and by Python's struct/zlib), every decode status in the
// documented check order, and encoders that never write past their buffer.

#include "hardware/wire_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace pab::hardware {
namespace {

using Bytes = std::vector<std::uint8_t>;

constexpr PacketShape kShape{7, 13};  // a Mercury-sized packet with MoCap LEDs (joints, LEDs)

// A quiet NaN with a payload: only a bit-exact copy keeps the payload.
const double kPayloadNan = std::bit_cast<double>(std::uint64_t{0x7FF80000DEADBEEFull});

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

bool sameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

void fillRandom(Eigen::VectorXd& v, std::mt19937_64& random) {
  std::normal_distribution<double> normal(0.0, 3.0);
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = normal(random);
}

SensorData randomSensors(PacketShape shape, std::mt19937_64& random) {
  SensorData data;
  data.resize(shape.joints, static_cast<std::size_t>(shape.leds));
  std::normal_distribution<double> normal(0.0, 3.0);
  data.time = 12.345678901234567;
  data.mocap_time = data.time - 0.004;
  fillRandom(data.motor_position, random);
  fillRandom(data.motor_velocity, random);
  fillRandom(data.joint_position, random);
  fillRandom(data.spring_deflection, random);
  if (shape.joints >= 4) {
    data.motor_velocity[2] = kPayloadNan;
    data.joint_position[0] = -0.0;
    data.spring_deflection[3] = std::numeric_limits<double>::denorm_min();
    data.motor_position[1] = -std::numeric_limits<double>::infinity();
  }
  data.imu.angular_velocity = {normal(random), normal(random), normal(random)};
  data.imu.linear_acceleration = {normal(random), normal(random), 9.81 + normal(random)};
  data.foot_contact = {true, false};
  for (std::size_t i = 0; i < data.leds.size(); ++i) {
    data.leds[i].position = {normal(random), normal(random), normal(random)};
    data.leds[i].visible = i % 3 != 1;  // every third LED hidden
  }
  return data;
}

JointCommand randomCommand(int joints, std::mt19937_64& random) {
  JointCommand command;
  command.resize(joints);
  fillRandom(command.q_desired, random);
  fillRandom(command.qdot_desired, random);
  fillRandom(command.tau_feedforward, random);
  if (joints >= 2) {
    command.qdot_desired[1] = -0.0;
    command.tau_feedforward[0] = kPayloadNan;
  }
  return command;
}

void expectSameBits(const SensorData& a, const SensorData& b) {
  EXPECT_TRUE(sameBits(a.time, b.time));
  EXPECT_TRUE(sameBits(a.mocap_time, b.mocap_time));
  EXPECT_TRUE(sameBits(a.motor_position, b.motor_position));
  EXPECT_TRUE(sameBits(a.motor_velocity, b.motor_velocity));
  EXPECT_TRUE(sameBits(a.joint_position, b.joint_position));
  EXPECT_TRUE(sameBits(a.spring_deflection, b.spring_deflection));
  EXPECT_TRUE(sameBits(a.imu.angular_velocity, b.imu.angular_velocity));
  EXPECT_TRUE(sameBits(a.imu.linear_acceleration, b.imu.linear_acceleration));
  EXPECT_EQ(a.foot_contact, b.foot_contact);
  ASSERT_EQ(a.leds.size(), b.leds.size());
  for (std::size_t i = 0; i < a.leds.size(); ++i) {
    EXPECT_TRUE(sameBits(a.leds[i].position, b.leds[i].position)) << "LED " << i;
    EXPECT_EQ(a.leds[i].visible, b.leds[i].visible) << "LED " << i;
  }
}

Bytes encoded(const SensorData& data, SensorPacketInfo info = {41, 40}) {
  Bytes packet(sensorPacketBytes({static_cast<int>(data.motor_position.size()), static_cast<int>(data.leds.size())}));
  EXPECT_EQ(encodeSensors(data, info, packet), packet.size());
  return packet;
}

Bytes encoded(const JointCommand& command, CommandPacketInfo info = {40, 0}) {
  Bytes packet(commandPacketBytes(static_cast<int>(command.q_desired.size())));
  EXPECT_EQ(encodeCommand(command, info, packet), packet.size());
  return packet;
}

// A SensorData sized to `shape` holding a recognisable value, to tell whether a
// failed decode wrote into it.
SensorData sentinelSensors(PacketShape shape) {
  SensorData data;
  data.resize(shape.joints, static_cast<std::size_t>(shape.leds));
  data.time = 42.0;
  data.motor_position.setConstant(42.0);
  return data;
}

void putU16(Bytes& packet, std::size_t offset, std::uint16_t value) {
  packet[offset] = static_cast<std::uint8_t>(value & 0xFF);
  packet[offset + 1] = static_cast<std::uint8_t>(value >> 8);
}

// ---------------------------------------------------------------- sizes ---

TEST(WireFormat, PacketSizesFollowTheLayout) {
  // header 16 + acked 4 + two times 16 + IMU 48 + contacts 2 + trailer 4 = 90,
  // then 4 doubles per joint and 3 doubles + 1 byte per LED.
  EXPECT_EQ(sensorPacketBytes({0, 0}), 90u);
  EXPECT_EQ(sensorPacketBytes(kShape), 90u + 32u * 7u + 25u * 13u);
  EXPECT_EQ(sensorPacketBytes({65535, 65535}), 90u + 32u * 65535u + 25u * 65535u);
  // header 16 + trailer 4, then 3 doubles per joint.
  EXPECT_EQ(commandPacketBytes(0), 20u);
  EXPECT_EQ(commandPacketBytes(7), 20u + 24u * 7u);
  EXPECT_EQ(sensorPacketBytes({-1, 0}), 0u);
  EXPECT_EQ(sensorPacketBytes({0, 65536}), 0u);
  EXPECT_EQ(commandPacketBytes(-1), 0u);
  EXPECT_EQ(commandPacketBytes(65536), 0u);
}

// ----------------------------------------------------------- round trip ---

TEST(WireFormat, SensorRoundTripIsBitIdentical) {
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 20; ++trial) {
    const SensorData sent = randomSensors(kShape, random);
    const SensorPacketInfo sent_info{0xFFFFFFF0u + static_cast<std::uint32_t>(trial), 123456789u};
    Bytes packet(sensorPacketBytes(kShape));
    ASSERT_EQ(encodeSensors(sent, sent_info, packet), 90u + 32u * 7u + 25u * 13u);

    SensorData received;
    received.resize(kShape.joints, kShape.leds);
    SensorPacketInfo info;
    ASSERT_EQ(decodeSensors(packet, kShape, received, info), DecodeStatus::Ok);
    expectSameBits(sent, received);
    EXPECT_EQ(info.sequence, sent_info.sequence);
    EXPECT_EQ(info.acked_command, sent_info.acked_command);
  }
}

TEST(WireFormat, CommandRoundTripIsBitIdentical) {
  std::mt19937_64 random(8);
  for (int trial = 0; trial < 20; ++trial) {
    const JointCommand sent = randomCommand(kShape.joints, random);
    const CommandPacketInfo sent_info{static_cast<std::uint32_t>(trial) * 977u,
                                      static_cast<std::uint8_t>(trial % 4)};
    Bytes packet(commandPacketBytes(kShape.joints));
    ASSERT_EQ(encodeCommand(sent, sent_info, packet), 20u + 24u * 7u);

    JointCommand received;
    received.resize(kShape.joints);
    CommandPacketInfo info;
    ASSERT_EQ(decodeCommand(packet, kShape.joints, received, info), DecodeStatus::Ok);
    EXPECT_TRUE(sameBits(sent.q_desired, received.q_desired));
    EXPECT_TRUE(sameBits(sent.qdot_desired, received.qdot_desired));
    EXPECT_TRUE(sameBits(sent.tau_feedforward, received.tau_feedforward));
    EXPECT_EQ(info.sequence, sent_info.sequence);
    EXPECT_EQ(info.flags, sent_info.flags);
  }
}

TEST(WireFormat, EmptyShapesRoundTrip) {
  SensorData sent;
  sent.resize(0, 0);
  sent.time = 1.5;
  SensorData received;
  received.resize(0, 0);
  SensorPacketInfo info;
  ASSERT_EQ(decodeSensors(encoded(sent, {3, 2}), {0, 0}, received, info), DecodeStatus::Ok);
  EXPECT_TRUE(sameBits(received.time, 1.5));
  EXPECT_EQ(info.sequence, 3u);

  JointCommand hello;
  hello.resize(0);
  JointCommand decoded;
  decoded.resize(0);
  CommandPacketInfo command_info;
  ASSERT_EQ(decodeCommand(encoded(hello, {9, kCommandHello}), 0, decoded, command_info), DecodeStatus::Ok);
  EXPECT_EQ(command_info.flags, kCommandHello);
}

// --------------------------------------------------------------- layout ---

TEST(WireFormat, CommandPacketBytesEqualHandWrittenPacket) {
  JointCommand command;
  command.resize(1);
  command.q_desired[0] = 1.0;       // 0x3FF0000000000000
  command.qdot_desired[0] = -2.0;   // 0xC000000000000000
  command.tau_feedforward[0] = 0.5; // 0x3FE0000000000000
  // The whole packet, written out by hand; the CRC from Python:
  //   zlib.crc32(bytes(<the 40 bytes before it>)) == 0x8EE28D84
  const Bytes expected = {
      0x50, 0x41, 0x42, 0x43,  // magic "PABC"
      0x01, 0x00,              // version 1
      0x01, 0x00,              // joints 1
      0x00, 0x00,              // leds 0
      0x02,                    // flags: goodbye
      0x00,                    // reserved
      0x04, 0x03, 0x02, 0x01,  // sequence 0x01020304
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F,  // q_desired 1.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC0,  // qdot_desired -2.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F,  // tau_feedforward 0.5
      0x84, 0x8D, 0xE2, 0x8E,  // crc32
  };
  EXPECT_EQ(encoded(command, {0x01020304u, kCommandGoodbye}), expected);
}

TEST(WireFormat, SensorPacketLayoutEqualsHandWrittenOffsets) {
  SensorData data;
  data.resize(1, 1);
  data.time = 0.25;
  data.mocap_time = -1.0;
  data.motor_position[0] = 1.5;
  data.motor_velocity[0] = 2.5;
  data.joint_position[0] = 3.5;
  data.spring_deflection[0] = 4.5;
  data.imu.angular_velocity = {0.1, 0.2, 0.3};
  data.imu.linear_acceleration = {9.0, 8.0, 7.0};
  data.foot_contact = {true, false};
  data.leds[0].position = {1.0, 2.0, 3.0};
  data.leds[0].visible = true;
  const Bytes packet = encoded(data, {7, 5});
  ASSERT_EQ(packet.size(), 147u);  // Python's struct.pack of the same fields + 4

  const Bytes header = {0x50, 0x41, 0x42, 0x53,  // magic "PABS"
                        0x01, 0x00,              // version 1
                        0x01, 0x00,              // joints 1
                        0x01, 0x00,              // leds 1
                        0x00, 0x00,              // flags, reserved
                        0x07, 0x00, 0x00, 0x00}; // sequence 7
  EXPECT_EQ(Bytes(packet.begin(), packet.begin() + 16), header);
  EXPECT_EQ(Bytes(packet.begin() + 16, packet.begin() + 20), (Bytes{0x05, 0x00, 0x00, 0x00}));  // acked
  auto doubleAt = [&](std::size_t offset) {
    double value;
    std::memcpy(&value, packet.data() + offset, sizeof(value));
    return value;
  };
  EXPECT_EQ(doubleAt(20), 0.25);   // time
  EXPECT_EQ(doubleAt(28), -1.0);   // mocap_time
  EXPECT_EQ(doubleAt(36), 1.5);    // motor_position
  EXPECT_EQ(doubleAt(44), 2.5);    // motor_velocity
  EXPECT_EQ(doubleAt(52), 3.5);    // joint_position
  EXPECT_EQ(doubleAt(60), 4.5);    // spring_deflection
  EXPECT_EQ(doubleAt(68), 0.1);    // gyro x
  EXPECT_EQ(doubleAt(84), 0.3);    // gyro z
  EXPECT_EQ(doubleAt(92), 9.0);    // accel x
  EXPECT_EQ(doubleAt(108), 7.0);   // accel z
  EXPECT_EQ(packet[116], 1);       // right contact
  EXPECT_EQ(packet[117], 0);       // left contact
  EXPECT_EQ(doubleAt(118), 1.0);   // LED x
  EXPECT_EQ(doubleAt(134), 3.0);   // LED z
  EXPECT_EQ(packet[142], 1);       // LED visible
  // zlib.crc32 of Python's struct.pack of the same 143 bytes: 0x7373A075.
  EXPECT_EQ(Bytes(packet.begin() + 143, packet.end()), (Bytes{0x75, 0xA0, 0x73, 0x73}));
}

// ------------------------------------------------------- decode statuses ---

class SensorDecode : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937_64 random(11);
    packet_ = encoded(randomSensors(kShape, random));
  }
  // Decodes `packet` into a sentinel-filled SensorData sized `out_shape`; on
  // failure also checks that neither out nor info was written.
  DecodeStatus decode(const Bytes& packet, PacketShape expected = kShape, PacketShape out_shape = kShape) {
    SensorData out = sentinelSensors(out_shape);
    SensorPacketInfo info{99, 98};
    const DecodeStatus status = decodeSensors(packet, expected, out, info);
    if (status != DecodeStatus::Ok) {
      EXPECT_EQ(out.time, 42.0);
      EXPECT_TRUE(out.motor_position.isConstant(42.0));
      EXPECT_EQ(info.sequence, 99u);
      EXPECT_EQ(info.acked_command, 98u);
    }
    return status;
  }
  Bytes packet_;
};

TEST_F(SensorDecode, IntactPacketIsOk) { EXPECT_EQ(decode(packet_), DecodeStatus::Ok); }

TEST_F(SensorDecode, TruncatedByOneByteIsTooShort) {
  // The header is whole and names the expected shape, so the length check
  // (after the shape check) is what fails.
  packet_.pop_back();
  EXPECT_EQ(decode(packet_), DecodeStatus::TooShort);
}

TEST_F(SensorDecode, ShorterThanTheHeaderIsTooShort) {
  EXPECT_EQ(decode(Bytes(packet_.begin(), packet_.begin() + 15)), DecodeStatus::TooShort);
  EXPECT_EQ(decode(Bytes{}), DecodeStatus::TooShort);
}

TEST_F(SensorDecode, WrongMagic) {
  packet_[3] = 'X';
  EXPECT_EQ(decode(packet_), DecodeStatus::BadMagic);
}

TEST_F(SensorDecode, VersionTwo) {
  putU16(packet_, 4, 2);
  EXPECT_EQ(decode(packet_), DecodeStatus::BadVersion);
}

TEST_F(SensorDecode, HeaderShapeDiffersFromExpected) {
  EXPECT_EQ(decode(packet_, {6, 13}, {6, 13}), DecodeStatus::ShapeMismatch);
  EXPECT_EQ(decode(packet_, {7, 12}, {7, 12}), DecodeStatus::ShapeMismatch);
  EXPECT_EQ(decode(packet_, {7, 0}, {7, 0}), DecodeStatus::ShapeMismatch);
}

TEST_F(SensorDecode, OutputSizedWrong) {
  EXPECT_EQ(decode(packet_, kShape, {6, 13}), DecodeStatus::ShapeMismatch);
  EXPECT_EQ(decode(packet_, kShape, {7, 12}), DecodeStatus::ShapeMismatch);
  SensorData out = sentinelSensors(kShape);
  out.spring_deflection.resize(0);  // one vector sized differently from the rest
  SensorPacketInfo info;
  EXPECT_EQ(decodeSensors(packet_, kShape, out, info), DecodeStatus::ShapeMismatch);
}

TEST_F(SensorDecode, OneFlippedBitAnywhereAfterTheHeaderIsBadChecksum) {
  for (std::size_t offset = 16; offset < packet_.size(); ++offset) {
    Bytes corrupted = packet_;
    corrupted[offset] ^= static_cast<std::uint8_t>(1u << (offset % 8));
    EXPECT_EQ(decode(corrupted), DecodeStatus::BadChecksum) << "byte " << offset;
  }
}

TEST_F(SensorDecode, FlippedReservedOrSequenceBitIsBadChecksum) {
  for (std::size_t offset : {10u, 11u, 12u, 15u}) {  // flags, reserved, sequence: not checked before the CRC
    Bytes corrupted = packet_;
    corrupted[offset] ^= 0x10;
    EXPECT_EQ(decode(corrupted), DecodeStatus::BadChecksum) << "byte " << offset;
  }
}

TEST_F(SensorDecode, OneExtraTrailingByteIsTooLong) {
  packet_.push_back(0);
  EXPECT_EQ(decode(packet_), DecodeStatus::TooLong);
}

TEST_F(SensorDecode, CommandPacketIsBadMagic) {
  JointCommand command;
  command.resize(kShape.joints);
  EXPECT_EQ(decode(encoded(command)), DecodeStatus::BadMagic);
}

class CommandDecode : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937_64 random(12);
    packet_ = encoded(randomCommand(kShape.joints, random), {77, kCommandGoodbye});
  }
  DecodeStatus decode(const Bytes& packet, int expected = kShape.joints, int out_joints = kShape.joints) {
    JointCommand out;
    out.resize(out_joints);
    out.q_desired.setConstant(42.0);
    CommandPacketInfo info{99, 0xFF};
    const DecodeStatus status = decodeCommand(packet, expected, out, info);
    if (status != DecodeStatus::Ok) {
      EXPECT_TRUE(out.q_desired.isConstant(42.0));
      EXPECT_EQ(info.sequence, 99u);
      EXPECT_EQ(info.flags, 0xFF);
    }
    return status;
  }
  Bytes packet_;
};

TEST_F(CommandDecode, IntactPacketIsOk) { EXPECT_EQ(decode(packet_), DecodeStatus::Ok); }

TEST_F(CommandDecode, TruncatedByOneByteIsTooShort) {
  packet_.pop_back();
  EXPECT_EQ(decode(packet_), DecodeStatus::TooShort);
  EXPECT_EQ(decode(Bytes(packet_.begin(), packet_.begin() + 15)), DecodeStatus::TooShort);
}

TEST_F(CommandDecode, WrongMagic) {
  packet_[0] ^= 0x01;
  EXPECT_EQ(decode(packet_), DecodeStatus::BadMagic);
}

TEST_F(CommandDecode, VersionTwo) {
  putU16(packet_, 4, 2);
  EXPECT_EQ(decode(packet_), DecodeStatus::BadVersion);
}

TEST_F(CommandDecode, HeaderShapeDiffersFromExpected) {
  EXPECT_EQ(decode(packet_, 6, 6), DecodeStatus::ShapeMismatch);
  EXPECT_EQ(decode(packet_, 8, 8), DecodeStatus::ShapeMismatch);
  Bytes with_leds = packet_;
  putU16(with_leds, 8, 1);  // a command carries no LEDs
  EXPECT_EQ(decode(with_leds), DecodeStatus::ShapeMismatch);
}

TEST_F(CommandDecode, OutputSizedWrong) { EXPECT_EQ(decode(packet_, 7, 6), DecodeStatus::ShapeMismatch); }

TEST_F(CommandDecode, OneFlippedBitInTheBodyIsBadChecksum) {
  for (std::size_t offset = 16; offset < packet_.size(); ++offset) {
    Bytes corrupted = packet_;
    corrupted[offset] ^= static_cast<std::uint8_t>(0x80u >> (offset % 8));
    EXPECT_EQ(decode(corrupted), DecodeStatus::BadChecksum) << "byte " << offset;
  }
  Bytes flags_flipped = packet_;
  flags_flipped[10] ^= kCommandHello;  // a flipped flag must not turn a command into a hello
  EXPECT_EQ(decode(flags_flipped), DecodeStatus::BadChecksum);
}

TEST_F(CommandDecode, OneExtraTrailingByteIsTooLong) {
  packet_.push_back(0);
  EXPECT_EQ(decode(packet_), DecodeStatus::TooLong);
}

TEST_F(CommandDecode, SensorPacketIsBadMagic) {
  std::mt19937_64 random(13);
  EXPECT_EQ(decode(encoded(randomSensors(kShape, random))), DecodeStatus::BadMagic);
}

TEST(WireFormat, StatusesHaveDistinctPhrases) {
  EXPECT_STREQ(toString(DecodeStatus::BadChecksum), "checksum mismatch");
  const DecodeStatus all[] = {DecodeStatus::Ok,           DecodeStatus::TooShort,      DecodeStatus::BadMagic,
                              DecodeStatus::BadVersion,   DecodeStatus::ShapeMismatch, DecodeStatus::BadChecksum,
                              DecodeStatus::TooLong};
  for (DecodeStatus a : all) {
    for (DecodeStatus b : all) {
      if (a != b) {
        EXPECT_STRNE(toString(a), toString(b));
      }
    }
  }
}

// -------------------------------------------------------------- encoders ---

// Runs `encode` on buffers 1 byte, half and all of `size` too small, each the
// front of a larger buffer, and checks that it returns 0 and writes no byte.
template <typename Encode>
void expectTooSmallWritesNothing(std::size_t size, Encode encode) {
  for (const std::size_t short_by : {std::size_t{1}, size / 2, size}) {
    Bytes buffer(size + 8, 0xAA);  // the encoder sees size - short_by bytes; the rest is a guard
    EXPECT_EQ(encode(std::span<std::uint8_t>(buffer.data(), size - short_by)), 0u) << "short by " << short_by;
    EXPECT_EQ(buffer, Bytes(size + 8, 0xAA)) << "short by " << short_by;
  }
}

TEST(WireFormat, EncodersReturnZeroForTooSmallBufferAndWriteNothing) {
  std::mt19937_64 random(14);
  const SensorData sensors = randomSensors(kShape, random);
  const JointCommand command = randomCommand(kShape.joints, random);
  expectTooSmallWritesNothing(sensorPacketBytes(kShape),
                              [&](std::span<std::uint8_t> out) { return encodeSensors(sensors, {}, out); });
  expectTooSmallWritesNothing(commandPacketBytes(kShape.joints),
                              [&](std::span<std::uint8_t> out) { return encodeCommand(command, {}, out); });
}

TEST(WireFormat, EncodersRejectSizesTheProtocolCannotCarry) {
  Bytes buffer(1 << 22);
  SensorData sensors;
  sensors.resize(7, 2);
  sensors.motor_velocity.resize(6);  // joint vectors of unequal sizes
  EXPECT_EQ(encodeSensors(sensors, {}, buffer), 0u);
  sensors.resize(0, 65536);  // one LED more than a u16 counts
  EXPECT_EQ(encodeSensors(sensors, {}, buffer), 0u);

  JointCommand command;
  command.resize(3);
  command.tau_feedforward.resize(2);
  EXPECT_EQ(encodeCommand(command, {}, buffer), 0u);
  command.resize(65536);
  EXPECT_EQ(encodeCommand(command, {}, buffer), 0u);
  command.resize(65535);
  EXPECT_EQ(encodeCommand(command, {}, buffer), commandPacketBytes(65535));
}

}  // namespace
}  // namespace pab::hardware
