#include "backends/sim_terrain.hpp"

#include "terrain/octomap_terrain.hpp"

namespace pab::runner {
namespace {

terrain::BumpTerrainParams bumpParams(const SimTerrainConfig& c) {
  terrain::BumpTerrainParams p;
  p.resolution = c.resolution;
  p.tile = c.tile;
  p.max_height = c.max_height;
  p.extent = c.extent;
  p.clear_half_width = c.clear_half_width;
  p.seed = c.seed;
  return p;
}

SourceLocation keyAt(const std::map<std::string, SourceLocation>& origins, const std::string& key) {
  for (std::string k = key;; k = k.substr(0, k.rfind('.'))) {
    if (const auto it = origins.find(k); it != origins.end()) return it->second;
    if (k.find('.') == std::string::npos) return {};
  }
}

}  // namespace

void validateTerrain(const SimTerrainConfig& config, const std::map<std::string, SourceLocation>& origins) {
  switch (config.kind) {
    case TerrainKind::flat:
      return;
    case TerrainKind::bumps: {
      // Point at the key that breaks the whole-voxel rule, the tile's first.
      const terrain::BumpTerrainParams p = bumpParams(config);
      try {
        terrain::validate(p, keyAt(origins, "sim.terrain.tile"));
      } catch (const InputError& e) {
        const bool height = e.reason().find("max_height") != std::string::npos;
        throw InputError(keyAt(origins, height ? "sim.terrain.max_height" : "sim.terrain.tile"), e.reason());
      }
      return;
    }
    case TerrainKind::file:
      if (config.file.empty())
        throw InputError(keyAt(origins, "sim.terrain.kind"), "sim.terrain.kind file needs sim.terrain.file (a .bt map)");
      (void)terrain::readTerrainFile(config.file, keyAt(origins, "sim.terrain.file"));
      return;
  }
}

std::unique_ptr<octomap::OcTree> makeTerrainTree(const SimTerrainConfig& config) {
  switch (config.kind) {
    case TerrainKind::flat:
      return nullptr;
    case TerrainKind::bumps:
      return terrain::makeBumpTerrain(bumpParams(config));
    case TerrainKind::file:
      return terrain::readTerrainFile(config.file, {config.file, 0, 0});
  }
  return nullptr;
}

std::shared_ptr<const terrain::HeightGrid> makeTerrainGrid(const SimTerrainConfig& config) {
  const std::unique_ptr<octomap::OcTree> tree = makeTerrainTree(config);
  if (!tree) return nullptr;
  return std::make_shared<const terrain::HeightGrid>(terrain::heightGridFromOcTree(*tree));
}

}  // namespace pab::runner
