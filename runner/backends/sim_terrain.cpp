#include "backends/sim_terrain.hpp"

#include "terrain/octomap_terrain.hpp"

namespace pab::runner {

std::unique_ptr<octomap::OcTree> makeTerrainTree(const SimTerrainConfig& config) {
  switch (config.kind) {
    case TerrainKind::flat:
      return nullptr;
    case TerrainKind::bumps:
      return terrain::makeBumpTerrain(config.bumps);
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
