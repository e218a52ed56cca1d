#include "backends/bridge_emulator.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "backends/closed_loop_setup.hpp"
#include "backends/sim_backend.hpp"
#include "backends/sim_terrain.hpp"
#include "experiment.hpp"
#include "hardware/udp_link.hpp"
#include "hardware/wire_format.hpp"
#include "sim/robot_description.hpp"

namespace pab::runner {

namespace {

SimBackendParams bridgeSimParams(const ClosedLoopSetup& setup, const Experiment& experiment) {
  SimBackendParams sp = setup.sim;
  sp.sim.seed = experiment.seed;  // backend sim's seed 0
  sp.sim.terrain = makeTerrainGrid(experiment.sim.terrain);
  // The hand at the release pushes the bridge's robot as it pushes seed 0 of backend sim.
  sp.push = releasePush(experiment.sim.release_push.impulse, experiment.sim.release_push.duration,
                        setup.controller.state_machine.startup.release_time, sp.sim.seed);
  return sp;
}

}  // namespace

struct BridgeEmulator::State {
  State(const Experiment& experiment, std::uint16_t port)
      : setup(makeClosedLoopSetup(experiment, experiment.sim.swing_adjustment)),
        params(bridgeSimParams(setup, experiment)),
        robot(sim::parseRobotDescription(setup.robot.urdf_text, setup.robot.urdf_path, params.sim.ankles,
                                         params.sim.model_mismatch),
              params),
        link(port, std::nullopt) {
    const model::Model model = buildControllerModel(setup.robot, params.sim.actuators);
    robot.place(model, startConfiguration(setup, model));
    sensors = robot.makeSensorData();
    wire = robot.makeSensorData();
    command.resize(static_cast<Eigen::Index>(setup.robot.config.actuated_joints.size()));
    shape = {static_cast<int>(sensors.motor_position.size()), static_cast<int>(sensors.leds.size())};
    in.resize(hardware::commandPacketBytes(shape.joints) + 1);  // + 1: a longer packet shows as one
    out.resize(hardware::sensorPacketBytes(shape));
  }
  ClosedLoopSetup setup;
  SimBackendParams params;
  SimBackend robot;
  hardware::UdpLink link;
  SensorData sensors;
  SensorData wire;  // sensors on the robot's clock (BridgeOptions::clock_offset)
  JointCommand command;
  hardware::PacketShape shape;
  std::vector<std::uint8_t> in, out;
  std::uint32_t sent = 0;     // sensor packets sent
  std::uint32_t applied = 0;  // sequence of the last command applied
  bool any_applied = false;

  void reply(const BridgeOptions& options, BridgeOutcome& outcome) {
    wire = sensors;  // same sizes: no allocation
    wire.time += options.clock_offset;
    if (wire.mocap_time >= 0.0) wire.mocap_time += options.clock_offset;
    const std::size_t bytes = hardware::encodeSensors(wire, {++sent, applied}, out);
    if (sent == options.drop_reply) {
      ++outcome.dropped;
      return;
    }
    link.send(std::span<const std::uint8_t>(out.data(), bytes));
  }
};

BridgeEmulator::BridgeEmulator(const Experiment& experiment, std::uint16_t port)
    : state_(std::make_unique<State>(experiment, port)) {}

BridgeEmulator::~BridgeEmulator() = default;

std::uint16_t BridgeEmulator::port() const { return state_->link.localPort(); }

BridgeOutcome BridgeEmulator::serve(const std::atomic<bool>& stop, const BridgeOptions& options) {
  using Clock = std::chrono::steady_clock;
  State& s = *state_;
  BridgeOutcome outcome;
  s.robot.read(s.sensors);
  Clock::time_point last_heard = Clock::now();
  constexpr double kPollPeriod = 0.05;  // s, how often Ctrl-C is noticed while waiting
  while (!stop.load(std::memory_order_relaxed)) {
    const double idle_timeout = s.any_applied ? options.session_timeout : options.idle_timeout;
    const double silent = std::chrono::duration<double>(Clock::now() - last_heard).count();
    if (silent >= idle_timeout) {
      outcome.end = BridgeOutcome::End::idle;
      break;
    }
    const std::size_t bytes = s.link.receive(s.in, std::min(kPollPeriod, idle_timeout - silent));
    if (bytes == 0) continue;
    hardware::CommandPacketInfo info;
    const auto status = hardware::decodeCommand(std::span<const std::uint8_t>(s.in.data(), std::min(bytes, s.in.size())),
                                                s.shape.joints, s.command, info);
    if (status != hardware::DecodeStatus::Ok) {
      ++outcome.undecodable;
      continue;
    }
    last_heard = Clock::now();
    if (info.flags & hardware::kCommandGoodbye) {
      outcome.end = BridgeOutcome::End::goodbye;
      break;
    }
    if (info.flags & hardware::kCommandHello) {
      s.any_applied = false;  // a new session: its commands count from 1 again (hardware/README.md rule 3)
      s.reply(options, outcome);  // the current state again; no time passes
      continue;
    }
    if (s.any_applied && info.sequence == s.applied) {  // its answer was lost: answer again, apply nothing
      ++outcome.repeated;
      s.reply(options, outcome);
      continue;
    }
    if (s.any_applied && static_cast<std::int32_t>(info.sequence - s.applied) < 0) {
      ++outcome.stale;
      continue;
    }
    s.robot.write(s.command);
    s.robot.advance();
    s.applied = info.sequence;
    s.any_applied = true;
    ++outcome.ticks;
    s.robot.read(s.sensors);
    s.reply(options, outcome);
  }
  outcome.time = s.sensors.time;
  return outcome;
}

}  // namespace pab::runner
