// `pab show NAME|FILE [--set key=value]...`: the fully resolved experiment,
// which `pab run` accepts as a file and resolves to the same configuration.
#include <iostream>

#include "command_registry.hpp"
#include "experiment_loader.hpp"

namespace {

struct ShowArgs {
  std::string experiment;
  std::vector<std::string> overrides;
};

void addShowCommand(CLI::App& app) {
  auto args = std::make_shared<ShowArgs>();
  auto* cmd = app.add_subcommand("show", "Print the fully resolved experiment as YAML");
  cmd->add_option("experiment", args->experiment, "embedded experiment name or path to a .yaml file")->required();
  cmd->add_option("--set", args->overrides, "override a key, e.g. --set planner.kappa=[0.1,0.1]")
      ->type_name("KEY=VALUE")->allow_extra_args(false);
  cmd->callback([args] {
    const auto resolved = pab::runner::resolveExperiment(args->experiment, args->overrides);
    std::cout << pab::runner::showExperiment(resolved);
  });
}

pab::cli::CommandRegistration show_registration{"show", 30, &addShowCommand};

}  // namespace
