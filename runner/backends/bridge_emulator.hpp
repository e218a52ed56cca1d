#pragma once
// The robot side of backend `hardware`, emulated: the ODE simulator of
// backend `sim` (SimBackend: SEAs and their low-level servo, passive ankles,
// sensors, the virtual spring until release) behind the UDP wire protocol of
// hardware/. It is what a real robot's bridge does, with a simulated robot:
//   hello      -> the current sensors (nothing applied, no time passes)
//   command    -> applied, one control tick simulated, then the sensors
//   the last command again (same sequence: its answer was lost)
//              -> the current sensors again, nothing applied
//   goodbye    -> the session ends
// Lockstep: the simulator advances one tick per command, so a run through the
// emulator equals the same run on backend sim, bit for bit. A controller that
// goes silent ends the session (the robot-side watchdog of hardware/README.md;
// a real robot would go limp into its safe damping state): after
// `idle_timeout` while waiting for the first command, after
// `session_timeout` once commands flow.

#include <atomic>
#include <cstdint>
#include <memory>

namespace pab::runner {

struct Experiment;

struct BridgeOptions {
  double idle_timeout = 5.0;  // s, silence before the first command; chosen: time to start `pab run`
  // s, silence after the first command: hardware/README.md's robot-side watchdog
  double session_timeout = 0.2;
  // s, the robot clock at the first packet: a bridge started this long before
  // the controller connected (hardware/README.md: time since the robot side started)
  double clock_offset = 0.0;
  std::uint64_t drop_reply = 0;  // tests: the n-th sensor packet (1, 2, ...) is not sent, as if lost; 0: none
};

struct BridgeOutcome {
  enum class End { goodbye, idle, stopped };
  End end = End::stopped;
  std::uint64_t ticks = 0;        // commands applied
  double time = 0.0;              // s, simulated
  std::uint64_t undecodable = 0;  // packets refused
  std::uint64_t stale = 0;        // old command sequences, ignored
  std::uint64_t repeated = 0;     // the last command again, answered without applying it
  std::uint64_t dropped = 0;      // sensor packets not sent (BridgeOptions::drop_reply)
};

class BridgeEmulator {
 public:
  // The simulated robot of `experiment` (its robot, seed and sim section: the
  // same robot backend sim builds for seed 0), placed in the controller's
  // start posture, listening on UDP `port` (0: any free port).
  BridgeEmulator(const Experiment& experiment, std::uint16_t port);
  ~BridgeEmulator();
  std::uint16_t port() const;
  // Serves one controller until it says goodbye, is silent for longer than
  // the options allow, or `stop` becomes true.
  BridgeOutcome serve(const std::atomic<bool>& stop, const BridgeOptions& options);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace pab::runner
