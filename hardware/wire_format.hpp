#pragma once
// The wire protocol between PAB and a robot (or the bridge emulator standing
// in for it): one UDP datagram per packet, SensorData up, JointCommand down.
// Little-endian, no padding, doubles as their exact IEEE-754 bits, so a
// decoded packet is bit-identical to what was encoded. Byte layout: README.md
// in this folder. Nothing here allocates: encode and decode run inside the
// control tick.

#include <cstddef>
#include <cstdint>
#include <span>

#include "common/signals.hpp"

namespace pab::hardware {

inline constexpr std::uint32_t kSensorMagic = 0x53424150;   // "PABS" as little-endian bytes
inline constexpr std::uint32_t kCommandMagic = 0x43424150;  // "PABC"
inline constexpr std::uint16_t kProtocolVersion = 1;

inline constexpr std::size_t kHeaderBytes = 16;   // magic, version, joints, leds, flags, reserved, sequence
inline constexpr std::size_t kTrailerBytes = 4;   // crc32 of every preceding byte
inline constexpr int kMaxPacketCount = 65535;     // joints and LEDs travel as u16

// How many joints and MoCap LEDs a packet carries: fixed per robot, checked on decode.
struct PacketShape {
  int joints = 0;
  int leds = 0;
};

// Command packet flags (bit set).
inline constexpr std::uint8_t kCommandHello = 1;    // "send me your sensors now": nothing is applied, the robot does not advance
inline constexpr std::uint8_t kCommandGoodbye = 2;  // the controller is done; the robot goes to its safe state

struct SensorPacketInfo {
  std::uint32_t sequence = 0;
  std::uint32_t acked_command = 0;  // sequence of the last command applied
};
struct CommandPacketInfo {
  std::uint32_t sequence = 0;
  std::uint8_t flags = 0;  // kCommandHello | kCommandGoodbye; other bits pass through
};

// TooShort: fewer bytes than the header, or than the header's shape implies.
// TooLong (an addition): more bytes than the header's shape implies.
enum class DecodeStatus { Ok, TooShort, BadMagic, BadVersion, ShapeMismatch, BadChecksum, TooLong };
const char* toString(DecodeStatus status);  // one short phrase, e.g. "checksum mismatch"

// Whole packet sizes, header and trailer included; 0 if a count is negative
// or above kMaxPacketCount.
std::size_t sensorPacketBytes(PacketShape shape);
std::size_t commandPacketBytes(int joints);

// Encoders write one whole packet into `out` and return its size, or 0 (and
// write nothing) if `out` is too small or the data's sizes do not fit the
// protocol (more than 65535 joints/LEDs, or joint vectors of unequal sizes).
// The sensor packet's shape is taken from `in` (motor_position.size(), leds.size()).
std::size_t encodeSensors(const SensorData& in, const SensorPacketInfo& info, std::span<std::uint8_t> out);
std::size_t encodeCommand(const JointCommand& in, const CommandPacketInfo& info, std::span<std::uint8_t> out);

// Decoders check, in this order: length >= header (TooShort), magic
// (BadMagic), version (BadVersion), shape in the header equals `expected`
// (joints, and leds for sensors; a command's leds must be 0) AND `out` is
// already sized to it (ShapeMismatch; SensorData::resize /
// JointCommand::resize: decoders never allocate), exact total length
// (TooShort / TooLong), CRC (BadChecksum). Only on Ok are `out` and `info`
// written. Booleans decode as byte != 0.
DecodeStatus decodeSensors(std::span<const std::uint8_t> in, PacketShape expected, SensorData& out,
                           SensorPacketInfo& info);
DecodeStatus decodeCommand(std::span<const std::uint8_t> in, int expected_joints, JointCommand& out,
                           CommandPacketInfo& info);

}  // namespace pab::hardware
