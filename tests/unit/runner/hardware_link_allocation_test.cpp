// HardwareLink's per-tick path (read, write, and a resend after a lost
// answer, skipping stale and undecodable packets on the way) allocates
// nothing: it runs inside the 1500 Hz control tick. The counter replaces the
// global allocator for this whole binary (tests/support/allocation_counter.hpp),
// so it counts the robot thread too, whose path is allocation-free as well.
#include <gtest/gtest.h>

#include <thread>

#include "backends/hardware_link.hpp"
#include "scripted_robot.hpp"
// Last: its malloc family must follow the system headers that declare them.
#include "support/allocation_counter.hpp"

namespace pab::runner {
namespace {

constexpr std::uint32_t kTicks = 200;
constexpr std::uint32_t kLost = 50;  // the answer to this command is lost once

TEST(HardwareLinkAllocation, TickPathAllocatesNothing) {
  test::ScriptedRobot robot;
  HardwareLink link(robot.params(), test::ScriptedRobot::kShape);
  std::thread robot_side([&] {
    std::uint32_t sequence = 0;
    bool lost = false;
    hardware::CommandPacketInfo info;
    while (robot.receive(info, 2.0)) {
      if (info.flags & hardware::kCommandGoodbye) return;
      if (info.flags & hardware::kCommandHello) {
        robot.send(sequence += 2, 0, 0.0);
        continue;
      }
      if (info.sequence == kLost && !lost) {
        lost = true;
        continue;
      }
      const double time = info.sequence / 1500.0;
      if (info.sequence % 10 == 0) {
        robot.send(sequence, info.sequence, time);                 // stale: an old sequence
        robot.send(sequence + 1, info.sequence, time, -1.0, true);  // undecodable
      }
      sequence += 2;
      robot.send(sequence, info.sequence, time);
    }
  });
  link.connect();  // the robot answers the hello (sequence 0) at time 0
  SensorData sensors = link.makeSensorData();
  JointCommand command;
  command.resize(test::ScriptedRobot::kShape.joints);
  command.q_desired.setConstant(0.1);

  test::AllocationCounter counter;
  try {
    for (std::uint32_t tick = 0; tick < kTicks; ++tick) {
      link.read(sensors);
      link.write(command);
    }
    link.read(sensors);
  } catch (const LinkLost& e) {  // the robot thread still ends at the goodbye below
    ADD_FAILURE() << e.what();
  }
  const long allocations = counter.count();
  link.goodbye();
  robot_side.join();
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(sensors.time, kTicks / 1500.0);
  // At least: on a loaded host the robot thread can be descheduled past the
  // resend period, so the link resends more and the robot answers those too.
  EXPECT_GE(link.stats().received, kTicks + 1);
  EXPECT_GE(link.stats().resent, 1u);
  EXPECT_GE(link.stats().stale, kTicks / 10);
  EXPECT_GE(link.stats().undecodable, kTicks / 10);
}

}  // namespace
}  // namespace pab::runner
