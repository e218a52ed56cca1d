#pragma once
// The experiment's `sim.terrain` (sim_backend_config.hpp) as the OctoMap it
// describes and the height grid the simulator's contacts query.

#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "backends/sim_backend_config.hpp"
#include "control/ground_map.hpp"
#include "terrain/height_grid.hpp"

namespace pab::runner {

// The simulator's height grid as the controller's ground map (sim.terrain_aware).
class HeightGridGroundMap final : public control::GroundMap {
 public:
  explicit HeightGridGroundMap(const terrain::HeightGrid& grid) : grid_(grid) {}
  double heightAt(double x, double y) const override { return grid_.heightAt(x, y); }

 private:
  const terrain::HeightGrid& grid_;
};

// The map (null for kind flat) and its height grid (null for kind flat: the
// simulator's own floor, bit-identical to runs before terrain existed).
// `config` is valid (validateSimExperiment checked it, at its keys).
std::unique_ptr<octomap::OcTree> makeTerrainTree(const SimTerrainConfig& config);
std::shared_ptr<const terrain::HeightGrid> makeTerrainGrid(const SimTerrainConfig& config);

}  // namespace pab::runner
