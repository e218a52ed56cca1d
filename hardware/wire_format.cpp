#include "hardware/wire_format.hpp"

#include <bit>
#include <cstring>
#include <limits>

#include "hardware/crc32.hpp"

namespace pab::hardware {

// Fields are memcpy'd in host order, which is the wire order only on a
// little-endian host; doubles must be IEEE-754 for their bits to mean the
// same on both ends.
static_assert(std::endian::native == std::endian::little, "the wire format is little-endian");
static_assert(std::numeric_limits<double>::is_iec559, "doubles travel as IEEE-754 bits");

namespace {

constexpr std::size_t kDouble = sizeof(double);
constexpr std::size_t kSensorFixedBody = 4 + 2 * kDouble + 6 * kDouble + 2;  // acked, times, IMU, contacts
constexpr std::size_t kSensorBytesPerJoint = 4 * kDouble;  // motor pos/vel, joint pos, spring deflection
constexpr std::size_t kSensorBytesPerLed = 3 * kDouble + 1;  // x y z, visible
constexpr std::size_t kCommandBytesPerJoint = 3 * kDouble;  // q_d, qdot_d, tau_ff

bool countFits(Eigen::Index count) { return count >= 0 && count <= kMaxPacketCount; }

// Sequential writer over a buffer whose size the caller has already checked.
class Writer {
 public:
  explicit Writer(std::uint8_t* out) : cursor_(out) {}
  template <typename T>
  void put(T value) {
    std::memcpy(cursor_, &value, sizeof(T));
    cursor_ += sizeof(T);
  }
  void put(const Eigen::VectorXd& values) {
    const std::size_t bytes = static_cast<std::size_t>(values.size()) * kDouble;
    if (bytes) std::memcpy(cursor_, values.data(), bytes);
    cursor_ += bytes;
  }
  void put(const Eigen::Vector3d& values) {
    for (int i = 0; i < 3; ++i) put(values[i]);
  }

 private:
  std::uint8_t* cursor_;
};

// Sequential reader over a buffer whose size the caller has already checked.
class Reader {
 public:
  explicit Reader(const std::uint8_t* in) : cursor_(in) {}
  template <typename T>
  T get() {
    T value;
    std::memcpy(&value, cursor_, sizeof(T));
    cursor_ += sizeof(T);
    return value;
  }
  void get(Eigen::VectorXd& values) {
    const std::size_t bytes = static_cast<std::size_t>(values.size()) * kDouble;
    if (bytes) std::memcpy(values.data(), cursor_, bytes);
    cursor_ += bytes;
  }
  void get(Eigen::Vector3d& values) {
    for (int i = 0; i < 3; ++i) values[i] = get<double>();
  }
  bool getBool() { return get<std::uint8_t>() != 0; }

 private:
  const std::uint8_t* cursor_;
};

struct Header {
  std::uint32_t magic = 0;
  std::uint16_t version = 0;
  std::uint16_t joints = 0;
  std::uint16_t leds = 0;
  std::uint8_t flags = 0;
  std::uint32_t sequence = 0;
};

void putHeader(Writer& writer, const Header& header) {
  writer.put(header.magic);
  writer.put(header.version);
  writer.put(header.joints);
  writer.put(header.leds);
  writer.put(header.flags);
  writer.put(std::uint8_t{0});  // reserved
  writer.put(header.sequence);
}

Header getHeader(Reader& reader) {
  Header header;
  header.magic = reader.get<std::uint32_t>();
  header.version = reader.get<std::uint16_t>();
  header.joints = reader.get<std::uint16_t>();
  header.leds = reader.get<std::uint16_t>();
  header.flags = reader.get<std::uint8_t>();
  reader.get<std::uint8_t>();  // reserved: ignored, the CRC covers it
  header.sequence = reader.get<std::uint32_t>();
  return header;
}

void putTrailer(std::uint8_t* packet, std::size_t size) {
  const std::size_t covered = size - kTrailerBytes;
  Writer(packet + covered).put(crc32({packet, covered}));
}

bool trailerMatches(std::span<const std::uint8_t> packet) {
  const std::size_t covered = packet.size() - kTrailerBytes;
  return Reader(packet.data() + covered).get<std::uint32_t>() == crc32(packet.first(covered));
}

// The checks common to both decoders up to the version; Ok to go on.
DecodeStatus checkPrefix(std::span<const std::uint8_t> in, std::uint32_t magic, Header& header) {
  if (in.size() < kHeaderBytes) return DecodeStatus::TooShort;
  Reader reader(in.data());
  header = getHeader(reader);
  if (header.magic != magic) return DecodeStatus::BadMagic;
  if (header.version != kProtocolVersion) return DecodeStatus::BadVersion;
  return DecodeStatus::Ok;
}

DecodeStatus checkLengthAndCrc(std::span<const std::uint8_t> in, std::size_t expected_bytes) {
  if (in.size() < expected_bytes) return DecodeStatus::TooShort;
  if (in.size() > expected_bytes) return DecodeStatus::TooLong;
  if (!trailerMatches(in)) return DecodeStatus::BadChecksum;
  return DecodeStatus::Ok;
}

}  // namespace

const char* toString(DecodeStatus status) {
  switch (status) {
    case DecodeStatus::Ok: return "ok";
    case DecodeStatus::TooShort: return "packet too short";
    case DecodeStatus::BadMagic: return "wrong magic (not a packet of this kind)";
    case DecodeStatus::BadVersion: return "unsupported protocol version";
    case DecodeStatus::ShapeMismatch: return "joint/LED count mismatch";
    case DecodeStatus::BadChecksum: return "checksum mismatch";
    case DecodeStatus::TooLong: return "packet too long";
  }
  return "unknown decode status";
}

std::size_t sensorPacketBytes(PacketShape shape) {
  if (!countFits(shape.joints) || !countFits(shape.leds)) return 0;
  return kHeaderBytes + kSensorFixedBody + static_cast<std::size_t>(shape.joints) * kSensorBytesPerJoint +
         static_cast<std::size_t>(shape.leds) * kSensorBytesPerLed + kTrailerBytes;
}

std::size_t commandPacketBytes(int joints) {
  if (!countFits(joints)) return 0;
  return kHeaderBytes + static_cast<std::size_t>(joints) * kCommandBytesPerJoint + kTrailerBytes;
}

std::size_t encodeSensors(const SensorData& in, const SensorPacketInfo& info, std::span<std::uint8_t> out) {
  const Eigen::Index joints = in.motor_position.size();
  const auto leds = static_cast<Eigen::Index>(in.leds.size());
  if (!countFits(joints) || !countFits(leds)) return 0;
  if (in.motor_velocity.size() != joints || in.joint_position.size() != joints ||
      in.spring_deflection.size() != joints)
    return 0;
  const std::size_t size = sensorPacketBytes({static_cast<int>(joints), static_cast<int>(leds)});
  if (out.size() < size) return 0;

  Writer writer(out.data());
  putHeader(writer, {kSensorMagic, kProtocolVersion, static_cast<std::uint16_t>(joints),
                     static_cast<std::uint16_t>(leds), 0, info.sequence});
  writer.put(info.acked_command);
  writer.put(in.time);
  writer.put(in.mocap_time);
  writer.put(in.motor_position);
  writer.put(in.motor_velocity);
  writer.put(in.joint_position);
  writer.put(in.spring_deflection);
  writer.put(in.imu.angular_velocity);
  writer.put(in.imu.linear_acceleration);
  writer.put(static_cast<std::uint8_t>(in.foot_contact[0]));
  writer.put(static_cast<std::uint8_t>(in.foot_contact[1]));
  for (const LedReading& led : in.leds) {
    writer.put(led.position);
    writer.put(static_cast<std::uint8_t>(led.visible));
  }
  putTrailer(out.data(), size);
  return size;
}

std::size_t encodeCommand(const JointCommand& in, const CommandPacketInfo& info, std::span<std::uint8_t> out) {
  const Eigen::Index joints = in.q_desired.size();
  if (!countFits(joints)) return 0;
  if (in.qdot_desired.size() != joints || in.tau_feedforward.size() != joints) return 0;
  const std::size_t size = commandPacketBytes(static_cast<int>(joints));
  if (out.size() < size) return 0;

  Writer writer(out.data());
  putHeader(writer, {kCommandMagic, kProtocolVersion, static_cast<std::uint16_t>(joints), 0, info.flags,
                     info.sequence});
  writer.put(in.q_desired);
  writer.put(in.qdot_desired);
  writer.put(in.tau_feedforward);
  putTrailer(out.data(), size);
  return size;
}

DecodeStatus decodeSensors(std::span<const std::uint8_t> in, PacketShape expected, SensorData& out,
                           SensorPacketInfo& info) {
  Header header;
  if (const DecodeStatus status = checkPrefix(in, kSensorMagic, header); status != DecodeStatus::Ok)
    return status;
  const Eigen::Index joints = expected.joints;
  const bool shape_matches = header.joints == expected.joints && header.leds == expected.leds &&
                             out.motor_position.size() == joints && out.motor_velocity.size() == joints &&
                             out.joint_position.size() == joints && out.spring_deflection.size() == joints &&
                             out.leds.size() == static_cast<std::size_t>(expected.leds);
  if (!shape_matches) return DecodeStatus::ShapeMismatch;
  if (const DecodeStatus status = checkLengthAndCrc(in, sensorPacketBytes(expected)); status != DecodeStatus::Ok)
    return status;

  Reader reader(in.data() + kHeaderBytes);
  info.sequence = header.sequence;
  info.acked_command = reader.get<std::uint32_t>();
  out.time = reader.get<double>();
  out.mocap_time = reader.get<double>();
  reader.get(out.motor_position);
  reader.get(out.motor_velocity);
  reader.get(out.joint_position);
  reader.get(out.spring_deflection);
  reader.get(out.imu.angular_velocity);
  reader.get(out.imu.linear_acceleration);
  out.foot_contact[0] = reader.getBool();
  out.foot_contact[1] = reader.getBool();
  for (LedReading& led : out.leds) {
    reader.get(led.position);
    led.visible = reader.getBool();
  }
  return DecodeStatus::Ok;
}

DecodeStatus decodeCommand(std::span<const std::uint8_t> in, int expected_joints, JointCommand& out,
                           CommandPacketInfo& info) {
  Header header;
  if (const DecodeStatus status = checkPrefix(in, kCommandMagic, header); status != DecodeStatus::Ok)
    return status;
  const Eigen::Index joints = expected_joints;
  const bool shape_matches = header.joints == expected_joints && header.leds == 0 &&
                             out.q_desired.size() == joints && out.qdot_desired.size() == joints &&
                             out.tau_feedforward.size() == joints;
  if (!shape_matches) return DecodeStatus::ShapeMismatch;
  if (const DecodeStatus status = checkLengthAndCrc(in, commandPacketBytes(expected_joints));
      status != DecodeStatus::Ok)
    return status;

  Reader reader(in.data() + kHeaderBytes);
  info.sequence = header.sequence;
  info.flags = header.flags;
  reader.get(out.q_desired);
  reader.get(out.qdot_desired);
  reader.get(out.tau_feedforward);
  return DecodeStatus::Ok;
}

}  // namespace pab::hardware
