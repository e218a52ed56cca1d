// `pab terrain NAME|FILE --out MAP.bt [--set key=value]...`: writes the OctoMap
// of the experiment's sim.terrain, to view (octovis) or edit and run again
// with sim.terrain.kind file.
#include <filesystem>
#include <iostream>

#include "backends/sim_terrain.hpp"
#include "command_registry.hpp"
#include "experiment_loader.hpp"
#include "terrain/octomap_terrain.hpp"

namespace {

struct TerrainArgs {
  std::string experiment;
  std::string out;
  std::vector<std::string> overrides;
};

void addTerrainCommand(CLI::App& app) {
  auto args = std::make_shared<TerrainArgs>();
  auto* cmd = app.add_subcommand("terrain", "Write the experiment's terrain (sim.terrain) as an OctoMap .bt file");
  cmd->add_option("experiment", args->experiment, "embedded experiment name or path to a .yaml file")->required();
  cmd->add_option("--out", args->out, "map file to create (never overwritten)")->required();
  cmd->add_option("--set", args->overrides, "override a key, e.g. --set sim.terrain.max_height=0.02")
      ->type_name("KEY=VALUE")->allow_extra_args(false);
  cmd->callback([args] {
    const auto resolved = pab::runner::resolveExperiment(args->experiment, args->overrides);
    const pab::runner::SimTerrainConfig& config = resolved.config.sim.terrain;
    const auto where = [&] {
      const auto it = resolved.origins.find("sim.terrain.kind");
      return it != resolved.origins.end() ? it->second : pab::SourceLocation{resolved.name, 0, 0};
    }();
    if (config.kind == pab::runner::TerrainKind::flat)
      throw pab::InputError(where, "sim.terrain.kind is flat: there is no map to write");
    if (std::filesystem::exists(args->out))
      throw pab::InputError({args->out, 0, 0}, "exists; maps are never overwritten (choose another --out)");
    const auto tree = pab::runner::makeTerrainTree(config);
    pab::terrain::writeTerrainFile(*tree, args->out);
    const pab::terrain::HeightGrid grid = pab::terrain::heightGridFromOcTree(*tree);
    std::cout << "wrote " << args->out << ": " << tree->getNumLeafNodes() << " leaves at " << grid.resolution
              << " m, " << grid.nx << " x " << grid.ny << " columns from (" << grid.x0 << ", " << grid.y0
              << ") m, tops 0 to " << grid.maxHeight() << " m\n";
  });
}

pab::cli::CommandRegistration terrain_registration{"terrain", 75, &addTerrainCommand};

}  // namespace
