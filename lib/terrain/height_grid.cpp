#include "terrain/height_grid.hpp"

#include <algorithm>
#include <cmath>

namespace pab::terrain {

namespace {

// [cells] added before the floor: a boundary x0 + i r, computed in doubles,
// divides to i less a few ulps and would floor into cell i - 1 (22 of the
// 201 points x0 + i r, r = 0.01 m, x0 = -1 m, did). Far above the rounding
// of any grid PAB builds (about 1e-12 at 1e4 cells), far below a cell.
constexpr double kBoundaryTolerance = 1e-9;

}  // namespace

double HeightGrid::heightAt(double x, double y) const {
  if (empty()) return 0.0;
  const double fx = std::floor((x - x0) / resolution + kBoundaryTolerance);
  const double fy = std::floor((y - y0) / resolution + kBoundaryTolerance);
  // Written so that NaN (which fails every comparison) is off the grid too,
  // never cast to an index; an infinity fails it as any far point does.
  if (!(fx >= 0.0 && fy >= 0.0 && fx < nx && fy < ny)) return 0.0;
  return top[static_cast<std::size_t>(fy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(fx)];
}

double HeightGrid::maxHeight() const { return top.empty() ? 0.0 : *std::max_element(top.begin(), top.end()); }

}  // namespace pab::terrain
