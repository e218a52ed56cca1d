#pragma once
// HeightGrid: the ground as the simulator's foot contacts see it, a 2-D grid
// of column tops over the floor plane z = 0. Plain data, no OctoMap: built
// from a voxel map by terrain/octomap_terrain.hpp, queried from lib/sim.
//
// Cell (i, j) covers x in [x0 + i r, x0 + (i + 1) r), y likewise, where r is
// the resolution; its value is the top of the terrain there [m]. The
// boundaries hold to 1e-9 of a cell, so that x0 + i r as computed in doubles
// is in cell i. The floor z = 0 is everywhere, so a cell (or a point outside
// the grid) with nothing on it reads 0, and a map cannot dig below the floor.

#include <vector>

namespace pab::terrain {

struct HeightGrid {
  double resolution = 0.0;  // [m] cell edge
  double x0 = 0.0, y0 = 0.0;  // [m] world corner of cell (0, 0)
  int nx = 0, ny = 0;       // cells along x and y
  std::vector<double> top;  // [m] nx * ny column tops, x fastest, each >= 0

  bool empty() const { return nx == 0 || ny == 0; }
  // Ground height [m] at world (x, y): the cell's top, 0 off the grid (also
  // for a NaN or infinite coordinate, a diverged simulation's). O(1).
  double heightAt(double x, double y) const;
  double maxHeight() const;  // [m] highest column top, 0 for an empty grid
};

}  // namespace pab::terrain
