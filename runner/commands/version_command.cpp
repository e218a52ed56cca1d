// `pab version` and `pab --version`: what this binary is.
#include <iostream>

#include "command_registry.hpp"

namespace {

void addVersionCommand(CLI::App& app) {
  app.set_version_flag("--version", "pab " PAB_VERSION);
  auto* cmd = app.add_subcommand("version", "Print the PAB version");
  cmd->callback([] { std::cout << "pab " << PAB_VERSION << "\n"; });
}

pab::cli::CommandRegistration version_registration{"version", 1000, &addVersionCommand};

}  // namespace
