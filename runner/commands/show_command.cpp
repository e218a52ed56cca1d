// `pab show NAME|FILE [--set key=value]... [--robot]`: the fully resolved
// experiment, which `pab run` accepts as a file and resolves to the same
// configuration; with --robot, its robot file resolved likewise. `pab show
// ROBOT --robot` with an embedded robot's name prints that robot.
#include <algorithm>
#include <iostream>

#include "command_registry.hpp"
#include "experiment_loader.hpp"

namespace {

struct ShowArgs {
  std::string experiment;
  std::vector<std::string> overrides;
  std::string seed;
  bool robot = false;
};

// A name that is an embedded robot's and no embedded experiment's.
bool isEmbeddedRobotOnly(const std::string& name) {
  const auto robots = pab::runner::robotNames();
  if (std::find(robots.begin(), robots.end(), name) == robots.end()) return false;
  const auto experiments = pab::runner::embeddedExperiments();
  return std::none_of(experiments.begin(), experiments.end(), [&](const auto& e) { return e.name == name; });
}

void addShowCommand(CLI::App& app) {
  auto args = std::make_shared<ShowArgs>();
  auto* cmd = app.add_subcommand("show", "Print the fully resolved experiment (or, with --robot, its robot file) as YAML");
  cmd->add_option("experiment", args->experiment,
                  "embedded experiment name or path to a .yaml file (with --robot also an embedded robot's name)")
      ->required();
  cmd->add_option("--set", args->overrides, "override a key, e.g. --set planner.kappa=[0.1,0.1]")
      ->type_name("KEY=VALUE")->allow_extra_args(false);
  cmd->add_option("--seed", args->seed, "first random seed, as pab run --seed (overrides `seed`)")
      ->type_name("UINT")->check(pab::cli::kWholeNumber);
  cmd->add_flag("--robot", args->robot,
                "print the experiment's robot file instead, fully resolved (extends applied; --set robot=NAME|FILE "
                "picks another)");
  cmd->callback([args] {
    if (args->robot && args->overrides.empty() && args->seed.empty() && isEmbeddedRobotOnly(args->experiment)) {
      std::cout << pab::runner::showRobot(pab::runner::loadRobot(args->experiment, pab::SourceLocation{}));
      return;
    }
    std::vector<std::string> overrides = args->overrides;
    if (!args->seed.empty()) overrides.push_back("seed=" + args->seed);  // after --set, as pab run applies it
    const auto resolved = pab::runner::resolveExperiment(args->experiment, overrides);
    std::cout << (args->robot ? pab::runner::showRobot(resolved) : pab::runner::showExperiment(resolved));
  });
}

pab::cli::CommandRegistration show_registration{"show", 30, &addShowCommand};

}  // namespace
