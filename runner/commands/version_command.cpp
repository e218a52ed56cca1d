// `pab version`: what this binary is.
#include <iostream>

#include "command_registry.hpp"

namespace {

void addVersionCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the PAB version");
  cmd->callback([] { std::cout << "pab " << PAB_VERSION << "\n"; });
}

pab::cli::CommandRegistration version_registration{"version", 1000, &addVersionCommand};

}  // namespace
