#pragma once
// The robot side of backend `hardware`, emulated: the ODE simulator of
// backend `sim` (SimBackend: SEAs and their low-level servo, passive ankles,
// sensors, the virtual spring until release) behind the UDP wire protocol of
// hardware/. It is what a real robot's bridge does, with a simulated robot:
//   hello      -> the current sensors (nothing applied, no time passes)
//   command    -> applied, one control tick simulated, then the sensors
//   goodbye    -> the session ends
// Lockstep: the simulator advances one tick per command, so a run through the
// emulator equals the same run on backend sim, bit for bit. A controller that
// goes silent for `idle_timeout` ends the session (the robot's watchdog; a
// real robot would go limp into its safe damping state).

#include <atomic>
#include <cstdint>
#include <memory>

namespace pab::runner {

struct Experiment;

struct BridgeOutcome {
  enum class End { goodbye, idle, stopped };
  End end = End::stopped;
  std::uint64_t ticks = 0;        // commands applied
  double time = 0.0;              // s, simulated
  std::uint64_t undecodable = 0;  // packets refused
  std::uint64_t stale = 0;        // repeated or old command sequences, ignored
};

class BridgeEmulator {
 public:
  // The simulated robot of `experiment` (its robot, seed and sim section: the
  // same robot backend sim builds for seed 0), placed in the controller's
  // start posture, listening on UDP `port` (0: any free port).
  BridgeEmulator(const Experiment& experiment, std::uint16_t port);
  ~BridgeEmulator();
  std::uint16_t port() const;
  // Serves one controller until it says goodbye, is silent for
  // `idle_timeout` s, or `stop` becomes true.
  BridgeOutcome serve(const std::atomic<bool>& stop, double idle_timeout);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace pab::runner
