// `pab terrain NAME|FILE --out MAP.bt [--set key=value]...`: writes the OctoMap
// of the experiment's sim.terrain, to view (octovis) or edit and run again
// with sim.terrain.kind file.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "backends/sim_terrain.hpp"
#include "command_registry.hpp"
#include "experiment_loader.hpp"
#include "terrain/octomap_terrain.hpp"

namespace {

namespace fs = std::filesystem;

// A bad --out is bad input, said before the map is made: its name, and a
// directory to create it in that takes a new file (probed with one).
void requireNewMapFile(const std::string& out) {
  const pab::SourceLocation where{"--out", 0, 0};
  if (out.empty() || fs::path(out).filename().empty())
    throw pab::InputError(where, "'" + out + "' names no file (give a path like maps/rough.bt)");
  std::error_code error;
  const fs::file_status status = fs::symlink_status(out, error);
  if (error && status.type() != fs::file_type::not_found)  // EACCES, ELOOP, ...: nothing said to exist
    throw pab::InputError(where, "cannot look at '" + out + "': " + error.message());
  if (status.type() != fs::file_type::not_found)
    throw pab::InputError({out, 0, 0}, "exists; maps are never overwritten (choose another --out)");
  const fs::path parent = fs::path(out).parent_path().empty() ? fs::path(".") : fs::path(out).parent_path();
  if (!fs::is_directory(parent, error))
    throw pab::InputError(where, "directory '" + parent.string() + "' does not exist (create it first)");
  // The process id keeps a concurrent pab terrain's probe (or a killed one's) out of the way.
  const fs::path probe =
      parent / ("." + fs::path(out).filename().string() + "." + std::to_string(::getpid()) + ".probe");
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0)
    throw pab::InputError(where, "cannot create a file in '" + parent.string() + "': " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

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
    requireNewMapFile(args->out);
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
