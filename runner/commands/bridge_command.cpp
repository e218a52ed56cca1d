// `pab bridge [NAME|FILE] [--port N] [--idle-timeout S] [--session-timeout S]
// [--clock-offset S] [--set key=value]...`:
// the simulated robot of an experiment behind backend hardware's UDP protocol,
// standing in for a real robot's bridge (runner/backends/bridge_emulator.hpp).
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "backends/bridge_emulator.hpp"
#include "command_registry.hpp"
#include "experiment_loader.hpp"
#include "hardware/udp_link.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }

struct BridgeArgs {
  std::string experiment = "mercury-hardware";
  std::vector<std::string> overrides;
  int port = 7700;
  pab::runner::BridgeOptions options;  // timeouts and clock offset: bridge_emulator.hpp says why
  std::uint64_t seed = 0;
};

const char* endName(pab::runner::BridgeOutcome::End end) {
  switch (end) {
    case pab::runner::BridgeOutcome::End::goodbye: return "the controller said goodbye";
    case pab::runner::BridgeOutcome::End::idle: return "the controller went silent (watchdog)";
    case pab::runner::BridgeOutcome::End::stopped: return "interrupted";
  }
  return "";
}

// CLI::PositiveNumber's error prints its range's upper end, DBL_MAX.
const CLI::Validator kPositiveSeconds(
    [](std::string& text) {
      double seconds = 0.0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seconds);
      const bool number = error == std::errc() && end == text.data() + text.size();
      return number && std::isfinite(seconds) && seconds > 0.0
                 ? std::string()
                 : "'" + text + "' is not a number of seconds > 0";
    },
    "SECONDS");

void addBridgeCommand(CLI::App& app) {
  auto args = std::make_shared<BridgeArgs>();
  auto* cmd = app.add_subcommand(
      "bridge", "Emulate a robot for backend hardware: the experiment's simulated robot behind the UDP protocol");
  cmd->add_option("experiment", args->experiment,
                  "experiment whose robot, seed and sim section to simulate (default mercury-hardware)");
  cmd->add_option("--port", args->port, "UDP port to listen on; 0: any free one (default 7700)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--idle-timeout", args->options.idle_timeout,
                  "seconds without a command that end the session before its first command (default 5)")
      ->check(kPositiveSeconds);
  cmd->add_option("--session-timeout", args->options.session_timeout,
                  "seconds without a command that end the session once commands flow: the robot-side watchdog "
                  "(default 0.2, hardware/README.md)")
      ->check(kPositiveSeconds);
  cmd->add_option("--clock-offset", args->options.clock_offset,
                  "robot clock at the first packet, s: as a bridge started this long before the controller (default 0)")
      ->check(CLI::Range(0.0, 1e9));
  // A test hook, not in --help: the N-th sensor packet is not sent, as a lost datagram.
  cmd->add_option("--drop-reply", args->options.drop_reply, "")->group("");
  auto* seed = cmd->add_option("--seed", args->seed, "simulator seed (overrides the experiment's `seed`)")
                   ->check(pab::cli::kWholeNumber);
  cmd->add_option("--set", args->overrides, "override a key of the experiment, e.g. --set sim.terrain.kind=bumps")
      ->type_name("KEY=VALUE")->allow_extra_args(false);
  cmd->footer(
      "Serves one controller (`pab run` of a backend-hardware experiment) in lockstep: one simulated tick per "
      "command, so the run equals the same one on backend sim. Its first line of stdout ends with the UDP port it listens on\n"
      "('... on UDP port N'; with --port 0, the free one it took).\n"
      "Exit status: 0 the controller said goodbye, 1 it went silent or the port could not be bound, "
      "2 bad input, 130 interrupted.");
  cmd->callback([args, seed] {
    std::vector<std::string> overrides = args->overrides;
    if (*seed) overrides.push_back("seed=" + std::to_string(args->seed));
    const auto resolved = pab::runner::resolveExperiment(args->experiment, overrides);
    pab::runner::BridgeEmulator bridge(resolved.config, static_cast<std::uint16_t>(args->port));
    std::printf("pab bridge: %s (%s, seed %llu) on UDP port %u\n", resolved.name.c_str(),
                resolved.config.robot.c_str(), static_cast<unsigned long long>(resolved.config.seed),
                static_cast<unsigned>(bridge.port()));
    std::fflush(stdout);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const pab::runner::BridgeOutcome outcome = bridge.serve(g_stop, args->options);
    std::fprintf(stderr,
                 "pab bridge: %s after %llu ticks (t = %.4f s simulated); %llu packets refused, %llu stale, "
                 "%llu repeated commands answered again, %llu replies dropped\n",
                 endName(outcome.end), static_cast<unsigned long long>(outcome.ticks), outcome.time,
                 static_cast<unsigned long long>(outcome.undecodable), static_cast<unsigned long long>(outcome.stale),
                 static_cast<unsigned long long>(outcome.repeated), static_cast<unsigned long long>(outcome.dropped));
    pab::cli::exitCode() = outcome.end == pab::runner::BridgeOutcome::End::goodbye ? 0
                           : outcome.end == pab::runner::BridgeOutcome::End::stopped ? 130 : 1;
  });
}

pab::cli::CommandRegistration bridge_registration{"bridge", 45, &addBridgeCommand};

}  // namespace
