#include "backends/hardware_link.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>

#include "config/value_codec.hpp"

namespace pab::runner {

namespace {

using Clock = std::chrono::steady_clock;

double secondsUntil(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// A newer sequence, modulo 2^32 (a link that runs for 33 days at 1500 Hz wraps).
bool newer(std::uint32_t sequence, std::uint32_t last) {
  return static_cast<std::int32_t>(sequence - last) > 0;
}

hardware::UdpLink openLink(const HardwareLinkParams& params) {
  try {
    return hardware::UdpLink(params.local_port, params.robot);
  } catch (const hardware::BindError& e) {  // the key a user can change
    throw hardware::BindError("hardware.local_port = " + std::to_string(params.local_port) + ": " + e.what());
  }
}

}  // namespace

HardwareLink::HardwareLink(const HardwareLinkParams& params, hardware::PacketShape shape)
    : params_(params),
      shape_(shape),
      link_(openLink(params)),
      in_(hardware::sensorPacketBytes(shape) + 1),  // + 1: a longer packet shows as one
      out_(hardware::commandPacketBytes(shape.joints)) {
  idle_command_.resize(shape.joints);
  pending_ = makeSensorData();
}

SensorData HardwareLink::makeSensorData() const {
  SensorData s;
  s.resize(shape_.joints, static_cast<std::size_t>(shape_.leds));
  return s;
}

std::string HardwareLink::robotName() const {
  return params_.robot.host + ":" + std::to_string(params_.robot.port);
}

std::string HardwareLink::trouble(const LinkStats& before) const {
  std::string why;
  if (stats_.undecodable > before.undecodable)
    why += ": " + std::to_string(stats_.undecodable - before.undecodable) + " packet(s) came but did not decode (" +
           hardware::toString(stats_.last_error) + "; this robot file has " + std::to_string(shape_.joints) +
           " joints and " + std::to_string(shape_.leds) + " MoCap LEDs)";
  // Packets that came but were skipped: a bridge that does not fill
  // acked_command, or repeats its sequence or time, looks silent otherwise.
  if (stats_.unacknowledged > before.unacknowledged)
    why += "; " + std::to_string(stats_.unacknowledged - before.unacknowledged) +
           " packet(s) came acknowledging an older command than the last sent (acked_command, hardware/README.md)";
  if (stats_.stale > before.stale)
    why += "; " + std::to_string(stats_.stale - before.stale) +
           " packet(s) came with an old or repeated sequence or robot time";
  if (stats_.send_failures > 0)
    why += "; " + std::to_string(stats_.send_failures) + " datagram(s) to the robot could not be sent (" +
           std::strerror(stats_.last_send_errno) + ")";
  return why;
}

bool HardwareLink::send(std::size_t bytes) {
  errno = 0;
  if (link_.send(std::span<const std::uint8_t>(out_.data(), bytes))) return true;
  ++stats_.send_failures;
  stats_.last_send_errno = errno;
  return false;
}

bool HardwareLink::receiveNext(SensorData& sensors, double timeout) {
  const Clock::time_point deadline = after(timeout);
  for (double left = timeout; left > 0.0; left = secondsUntil(deadline)) {
    const std::size_t bytes = link_.receive(in_, left);
    if (bytes == 0) return false;
    hardware::SensorPacketInfo info;
    const hardware::DecodeStatus status =
        hardware::decodeSensors(std::span<const std::uint8_t>(in_.data(), std::min(bytes, in_.size())), shape_,
                                sensors, info);
    if (status != hardware::DecodeStatus::Ok) {
      ++stats_.undecodable;
      stats_.last_error = status;
      continue;
    }
    // A robot's clock only moves on: a packet that is not later than the last
    // one used (a duplicate, a reordered one) is old news.
    if (have_sequence_ && (!newer(info.sequence, last_sequence_) || !(sensors.time > last_time_))) {
      ++stats_.stale;
      continue;
    }
    // Once a command is out, only its answer will do: an answer to an earlier
    // one (a repeated hello's, a late one) would run the loop a tick behind.
    if (command_bytes_ > 0 && info.acked_command != command_sequence_) {
      ++stats_.unacknowledged;
      continue;
    }
    if (!have_sequence_) stats_.time_origin = sensors.time;
    have_sequence_ = true;
    last_sequence_ = info.sequence;
    last_time_ = sensors.time;
    ++stats_.received;
    sensors.time -= stats_.time_origin;
    // A MoCap frame from before the session reads as none yet (< 0) until the next one.
    if (sensors.mocap_time >= 0.0) sensors.mocap_time -= stats_.time_origin;
    return true;
  }
  return false;
}

void HardwareLink::connect() {
  const Clock::time_point deadline = after(params_.connect_timeout);
  hardware::CommandPacketInfo hello{command_sequence_, hardware::kCommandHello};
  for (double left = params_.connect_timeout; left > 0.0; left = secondsUntil(deadline)) {
    send(hardware::encodeCommand(idle_command_, hello, out_));
    if (receiveNext(pending_, std::min(left, params_.hello_period))) {
      has_pending_ = true;
      connected_ = true;
      return;
    }
  }
  std::string why = "no sensor packet from the robot at " + robotName() + " within " +
                    config::formatDouble(params_.connect_timeout) + " s" + trouble(LinkStats{});
  if (stats_.undecodable == 0 && stats_.send_failures == 0) why += " (is its bridge running? `pab bridge` emulates one)";
  throw LinkLost(why);
}

void HardwareLink::read(SensorData& sensors) {
  if (has_pending_) {
    has_pending_ = false;
    sensors = pending_;  // same sizes: no allocation
    return;
  }
  const LinkStats before = stats_;  // a copy of counters: no allocation
  const double resend_after = params_.resend_periods * params_.time_step;
  const Clock::time_point deadline = after(params_.timeout);
  for (double left = params_.timeout; left > 0.0; left = secondsUntil(deadline)) {
    if (receiveNext(sensors, std::min(left, resend_after))) return;
    // The command or its answer was lost: the same command, same sequence,
    // which the robot answers without applying it twice (hardware/README.md).
    if (command_bytes_ > 0 && secondsUntil(deadline) > 0.0 && send(command_bytes_)) ++stats_.resent;
  }
  throw LinkLost("the robot at " + robotName() + " sent no sensor packet for " +
                 config::formatDouble(params_.timeout) + " s (watchdog)" + trouble(before));
}

void HardwareLink::write(const JointCommand& command) {
  const std::size_t bytes = hardware::encodeCommand(command, {command_sequence_ + 1, 0}, out_);
  if (bytes == 0)  // a caller's bug, not the robot's: say so rather than wait for an answer
    throw std::invalid_argument("HardwareLink::write: a command of " + std::to_string(command.q_desired.size()) +
                                " joints for a robot of " + std::to_string(shape_.joints));
  ++command_sequence_;
  command_bytes_ = bytes;
  if (send(bytes)) ++stats_.sent;
}

HardwareLink::~HardwareLink() {
  try {
    goodbye();
  } catch (...) {  // a destructor must not throw; the robot's watchdog remains
  }
}

void HardwareLink::goodbye() {
  if (!connected_) return;
  connected_ = false;
  ++command_sequence_;
  const std::size_t bytes = hardware::encodeCommand(idle_command_, {command_sequence_, hardware::kCommandGoodbye}, out_);
  if (bytes == 0) return;
  for (int i = 0; i < kGoodbyes; ++i) {
    if (i > 0) std::this_thread::sleep_for(std::chrono::duration<double>(params_.time_step));
    send(bytes);
  }
  command_bytes_ = 0;
}

}  // namespace pab::runner
