#include "backends/hardware_link.hpp"

#include <chrono>
#include <string>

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

}  // namespace

HardwareLink::HardwareLink(const HardwareLinkParams& params, hardware::PacketShape shape)
    : params_(params),
      shape_(shape),
      link_(params.local_port, params.robot),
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
    // one used (a second answer to a repeated hello, a duplicate) is old news.
    if (have_sequence_ && (!newer(info.sequence, last_sequence_) || !(sensors.time > last_time_))) {
      ++stats_.stale;
      continue;
    }
    have_sequence_ = true;
    last_sequence_ = info.sequence;
    last_time_ = sensors.time;
    ++stats_.received;
    if (stats_.sent > 0 && info.acked_command != command_sequence_) ++stats_.unacknowledged;
    return true;
  }
  return false;
}

void HardwareLink::connect() {
  const Clock::time_point deadline = after(params_.connect_timeout);
  hardware::CommandPacketInfo hello{command_sequence_, hardware::kCommandHello};
  for (double left = params_.connect_timeout; left > 0.0; left = secondsUntil(deadline)) {
    const std::size_t bytes = hardware::encodeCommand(idle_command_, hello, out_);
    link_.send(std::span<const std::uint8_t>(out_.data(), bytes));
    if (receiveNext(pending_, std::min(left, params_.hello_period))) {
      has_pending_ = true;
      connected_ = true;
      return;
    }
  }
  std::string why = "no sensor packet from the robot at " + robotName() + " within " +
                    config::formatDouble(params_.connect_timeout) + " s";
  if (stats_.undecodable > 0)
    why += ": " + std::to_string(stats_.undecodable) + " packet(s) came but did not decode (" +
           hardware::toString(stats_.last_error) + "; this robot file has " + std::to_string(shape_.joints) +
           " joints and " + std::to_string(shape_.leds) + " MoCap LEDs)";
  else
    why += " (is its bridge running? `pab bridge` emulates one)";
  throw LinkLost(why);
}

void HardwareLink::read(SensorData& sensors) {
  if (has_pending_) {
    has_pending_ = false;
    sensors = pending_;  // same sizes: no allocation
    return;
  }
  if (!receiveNext(sensors, params_.timeout))
    throw LinkLost("the robot at " + robotName() + " sent no sensor packet for " +
                   config::formatDouble(params_.timeout) + " s (watchdog)");
}

void HardwareLink::write(const JointCommand& command) {
  ++command_sequence_;
  const std::size_t bytes = hardware::encodeCommand(command, {command_sequence_, 0}, out_);
  if (bytes > 0 && link_.send(std::span<const std::uint8_t>(out_.data(), bytes))) ++stats_.sent;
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
  if (bytes > 0) link_.send(std::span<const std::uint8_t>(out_.data(), bytes));
}

}  // namespace pab::runner
