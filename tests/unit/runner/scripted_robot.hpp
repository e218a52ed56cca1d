#pragma once
// A robot played by a test, for HardwareLink: a UdpLink on the robot's side
// of the protocol (hardware/README.md) that receives command packets and
// sends the sensor packets the test scripts (any sequence, acknowledgement,
// robot time, or a broken checksum). Send, receive and answer allocate
// nothing, so a robot thread can run inside an allocation count.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <thread>

#include "backends/hardware_link.hpp"
#include "hardware/udp_link.hpp"
#include "hardware/wire_format.hpp"

namespace pab::test {

class ScriptedRobot {
 public:
  static constexpr hardware::PacketShape kShape{6, 2};  // chosen: small, with LEDs

  ScriptedRobot() : socket_(0, std::nullopt) {
    sensors_.resize(kShape.joints, kShape.leds);
    command_.resize(kShape.joints);
  }

  // Link parameters aimed at this robot: 1500 Hz, watchdog `timeout` s.
  runner::HardwareLinkParams params(double timeout = 0.1) const {
    runner::HardwareLinkParams p;
    p.robot = {"127.0.0.1", socket_.localPort()};
    p.time_step = 1.0 / 1500.0;
    p.timeout = timeout;
    p.connect_timeout = 2.0;
    p.hello_period = 0.5;
    return p;
  }

  // One sensor packet; `corrupt` flips a CRC bit.
  void send(std::uint32_t sequence, std::uint32_t acked, double time, double mocap_time = -1.0,
            bool corrupt = false) {
    sensors_.time = time;
    sensors_.mocap_time = mocap_time;
    const std::size_t bytes = hardware::encodeSensors(sensors_, {sequence, acked}, out_);
    if (corrupt) out_[bytes - 1] ^= 1;
    socket_.send(std::span<const std::uint8_t>(out_.data(), bytes));
  }

  // The next command packet within `timeout` s, its sequence and flags in `info`; false if none.
  bool receive(hardware::CommandPacketInfo& info, double timeout = 1.0) {
    const std::size_t bytes = socket_.receive(in_, timeout);
    if (bytes == 0) return false;
    return hardware::decodeCommand(std::span<const std::uint8_t>(in_.data(), bytes), kShape.joints, command_,
                                   info) == hardware::DecodeStatus::Ok;
  }

  // link.connect(), with the robot answering the first hello by `answers`
  // sensor packets: sequence 1, 2, ..., acknowledging 0, at robot times
  // `time`, `time` + 1 us, ... (a robot whose clock moves between hellos).
  bool connect(runner::HardwareLink& link, double time, int answers = 1) {
    bool ok = false;
    std::thread robot([&] {
      hardware::CommandPacketInfo info;
      ok = receive(info, 2.0) && (info.flags & hardware::kCommandHello);
      for (int i = 0; i < answers; ++i) send(static_cast<std::uint32_t>(i + 1), 0, time + i * 1e-6);
    });
    link.connect();
    robot.join();
    return ok;
  }

 private:
  hardware::UdpLink socket_;
  SensorData sensors_;
  JointCommand command_;
  std::array<std::uint8_t, 1024> in_{}, out_{};
};

}  // namespace pab::test
