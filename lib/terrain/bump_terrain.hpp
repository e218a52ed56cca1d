#pragma once
// Parameters of the generated bump terrain (terrain/octomap_terrain.hpp makes
// the map). Light header: experiment files describe these fields.

#include <cstdint>
#include <string>
#include <vector>

namespace pab::terrain {

// Square tiles of random height on the floor, a flat square kept clear around
// the origin where the robot stands up. Heights are whole voxels: 0, r, 2r, ...
// up to max_height, each level equally likely. Every default chosen for
// Mercury: 1 cm voxels, 0.1 m tiles (half a sole) of 0 or 1 cm over 2 m x 2 m.
struct BumpTerrainParams {
  double resolution = 0.01;       // [m] voxel edge r (OctoMap's, cubic voxels)
  double tile = 0.1;              // [m] tile edge, a whole number of voxels
  double max_height = 0.01;       // [m] highest tile, a whole number of voxels
  double extent = 2.0;            // [m] the tiles cover [-extent/2, extent/2]^2
  double clear_half_width = 0.3;  // [m] tiles overlapping this square around the origin stay at 0 (chosen: the start stance, feet 0.13 m out, and its first steps on flat ground)
  std::uint64_t seed = 1;         // tile heights (the map's own seed)
};

// n when length = n * resolution (to a part in 1e6 of a voxel), else -1.
long wholeVoxels(double length, double resolution);

// Every inconsistency, one sentence each, starting with the field's name
// ("tile must be a whole number (>= 1) of voxels"); empty when valid.
std::vector<std::string> problems(const BumpTerrainParams& params);

}  // namespace pab::terrain
