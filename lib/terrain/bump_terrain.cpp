#include "terrain/bump_terrain.hpp"

#include <cmath>

namespace pab::terrain {

long wholeVoxels(double length, double resolution) {
  const double n = std::round(length / resolution);
  return std::abs(length - n * resolution) <= 1e-6 * resolution ? static_cast<long>(n) : -1;
}

std::vector<std::string> problems(const BumpTerrainParams& p) {
  std::vector<std::string> out;
  if (!(p.resolution > 0.0)) {
    out.push_back("resolution must be > 0 m");
    return out;  // the voxel counts below need it
  }
  if (wholeVoxels(p.tile, p.resolution) < 1) out.push_back("tile must be a whole number (>= 1) of voxels");
  if (p.max_height < 0.0 || wholeVoxels(p.max_height, p.resolution) < 0)
    out.push_back("max_height must be a whole number (>= 0) of voxels");
  if (!(p.extent > 0.0)) out.push_back("extent must be > 0 m");
  if (p.clear_half_width < 0.0) out.push_back("clear_half_width must be >= 0 m");
  return out;
}

}  // namespace pab::terrain
