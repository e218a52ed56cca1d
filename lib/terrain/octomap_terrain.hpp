#pragma once
// Terrain from OctoMap (Hornung et al. 2013): voxel maps read from .bt files
// or generated here, and the height grid the simulator takes from them.
//
// A generated map is written by voxel keys at voxel centres: a point on a
// voxel boundary would fall on either side of it (shared/reference/
// dependencies.md, "OctoMap").

#include <cstdint>
#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "common/input_error.hpp"
#include "terrain/height_grid.hpp"

namespace pab::terrain {

// Square tiles of random height on the floor, a flat square kept clear around
// the origin where the robot stands up. Heights are whole voxels: 0, r, 2r, ...
// up to max_height, each level equally likely.
struct BumpTerrainParams {
  double resolution = 0.01;   // [m] voxel edge r (OctoMap's, cubic voxels)
  double tile = 0.1;          // [m] tile edge, a whole number of voxels
  double max_height = 0.01;   // [m] highest tile, a whole number of voxels
  double extent = 2.0;        // [m] the tiles cover [-extent/2, extent/2]^2
  double clear_half_width = 0.3;  // [m] tiles within this of the origin (x and y) stay at 0
  std::uint64_t seed = 1;     // tile heights
};

// Throws InputError at `where` unless resolution > 0, tile and max_height are
// whole numbers of voxels (tile >= r, max_height >= 0) and extent > 0.
void validate(const BumpTerrainParams& params, const SourceLocation& where);

std::unique_ptr<octomap::OcTree> makeBumpTerrain(const BumpTerrainParams& params);

// Reads an OctoMap binary file (.bt). Throws InputError at `where` when the
// file is missing or is not one.
std::unique_ptr<octomap::OcTree> readTerrainFile(const std::string& path, const SourceLocation& where);
// Writes `tree` as a .bt file; throws std::runtime_error when it cannot.
void writeTerrainFile(const octomap::OcTree& tree, const std::string& path);

// Column tops of the occupied voxels on a grid at the tree's resolution over
// the map's x-y extent (pruned leaves cover all their cells).
HeightGrid heightGridFromOcTree(const octomap::OcTree& tree);

}  // namespace pab::terrain
