// `pab list`: the embedded experiments, robots and backends.
#include <cstdio>

#include "backend.hpp"
#include "command_registry.hpp"
#include "experiment_loader.hpp"
#include "robot_config.hpp"
#include "sweep_file.hpp"

namespace {

void addListCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("list", "List the embedded experiments and sweeps (and robots and backends)");
  cmd->callback([] {
    const auto experiments = pab::runner::embeddedExperiments();
    std::size_t width = 0;
    for (const auto& e : experiments) width = std::max(width, e.name.size());
    std::printf("Experiments (pab run NAME, pab show NAME):\n");
    for (const auto& e : experiments)
      std::printf("  %-*s  %s\n", static_cast<int>(width), e.name.c_str(), e.description.c_str());
    const auto sweeps = pab::runner::embeddedSweeps();
    std::printf("Sweeps (pab sweep NAME):\n");
    for (const auto& sweep : sweeps)
      std::printf("  %-*s  %s\n", static_cast<int>(width), sweep.name.c_str(), sweep.description.c_str());
    std::printf("Robots:\n");
    for (const auto& r : pab::runner::robotNames()) std::printf("  %s\n", r.c_str());
    std::printf("Backends:\n");
    for (const auto& b : pab::runner::backends())
      std::printf("  %-*s  %s\n", static_cast<int>(width), b.name.c_str(), b.description.c_str());
  });
}

pab::cli::CommandRegistration list_registration{"list", 20, &addListCommand};

}  // namespace
