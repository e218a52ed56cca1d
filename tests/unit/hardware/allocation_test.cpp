// encode, decode, send, receive and drain allocate nothing after construction:
// they run inside the 1500 Hz control tick. The counter replaces the global
// allocator for this whole binary (tests/support/allocation_counter.hpp).

#include <gtest/gtest.h>

#include <array>

#include "hardware/udp_link.hpp"
#include "hardware/wire_format.hpp"
// Last: its malloc family must follow the system headers that declare them.
#include "support/allocation_counter.hpp"

namespace pab::hardware {
namespace {

constexpr PacketShape kShape{7, 13};

TEST(Allocation, CounterSeesAnAllocation) {  // the zero below means something
  test::AllocationCounter counter;
  Eigen::VectorXd heap(64);
  heap.setZero();
  EXPECT_GE(counter.count(), 1);
}

TEST(Allocation, TickPathAllocatesNothing) {
  UdpLink robot(0, std::nullopt);
  UdpLink controller(0, Endpoint{"127.0.0.1", robot.localPort()});
  UdpLink stranger(0, Endpoint{"127.0.0.1", controller.localPort()});
  SensorData sensors;
  sensors.resize(kShape.joints, kShape.leds);
  sensors.leds[4].visible = true;
  SensorData sensors_in;
  sensors_in.resize(kShape.joints, kShape.leds);
  JointCommand command;
  command.resize(kShape.joints);
  command.q_desired.setConstant(0.3);
  JointCommand command_in;
  command_in.resize(kShape.joints);
  std::array<std::uint8_t, 1024> out{};
  std::array<std::uint8_t, 1024> in{};
  std::array<std::uint8_t, 4> tiny{};
  SensorPacketInfo sensor_info;
  CommandPacketInfo command_info;

  test::AllocationCounter counter;
  long received_ok = 0;
  for (std::uint32_t tick = 1; tick <= 200; ++tick) {
    const std::size_t command_bytes = encodeCommand(command, {tick, 0}, out);
    controller.send(std::span(out).first(command_bytes));
    const std::size_t got_command = robot.receive(in, 1.0);
    if (decodeCommand(std::span(in).first(got_command), kShape.joints, command_in, command_info) ==
        DecodeStatus::Ok)
      ++received_ok;

    stranger.send(std::span(out).first(command_bytes));  // discarded by the controller's receive
    sensors.time = tick / 1500.0;
    const std::size_t sensor_bytes = encodeSensors(sensors, {tick, command_info.sequence}, out);
    robot.send(std::span(out).first(sensor_bytes));
    const std::size_t got_sensors = controller.receive(in, 1.0);
    if (decodeSensors(std::span(in).first(got_sensors), kShape, sensors_in, sensor_info) == DecodeStatus::Ok)
      ++received_ok;

    controller.receive(in, 0.0005);  // empty: waits in ppoll and times out
    robot.send(std::span(out).first(sensor_bytes));
    controller.receive(tiny, 1.0);  // truncated
    robot.send(std::span(out).first(sensor_bytes));
    controller.drain();
    decodeSensors(std::span(out).first(sensor_bytes - 1), kShape, sensors_in, sensor_info);  // a failure path
  }
  const long allocations = counter.count();
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(received_ok, 400);  // the loop did exchange every packet
  EXPECT_EQ(command_in.q_desired[6], 0.3);
  EXPECT_EQ(sensor_info.acked_command, 200u);
}

}  // namespace
}  // namespace pab::hardware
