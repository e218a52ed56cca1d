#pragma once
// Terrain from OctoMap (Hornung et al. 2013): voxel maps read from .bt files
// or generated here, and the height grid the simulator takes from them.
//
// A generated map is written by voxel keys at voxel centres: a point on a
// voxel boundary would fall on either side of it (shared/reference/
// dependencies.md, "OctoMap").

#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "common/input_error.hpp"
#include "terrain/bump_terrain.hpp"
#include "terrain/height_grid.hpp"

namespace pab::terrain {

// The map of `params` (valid: problems(params) empty).
std::unique_ptr<octomap::OcTree> makeBumpTerrain(const BumpTerrainParams& params);

// Reads an OctoMap binary file (.bt). Throws InputError at `where` when the
// file is missing or is not one.
std::unique_ptr<octomap::OcTree> readTerrainFile(const std::string& path, const SourceLocation& where);
// Writes `tree` as a new .bt file, whole or not at all (a temporary file
// beside it, then linked to its name); never replaces an existing file.
// Throws std::runtime_error naming the file and the cause when it cannot.
void writeTerrainFile(const octomap::OcTree& tree, const std::string& path);

// Column tops of the occupied voxels on a grid at the tree's resolution over
// the map's x-y extent (pruned leaves cover all their cells).
HeightGrid heightGridFromOcTree(const octomap::OcTree& tree);

}  // namespace pab::terrain
