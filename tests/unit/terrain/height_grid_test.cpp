// HeightGrid::heightAt on a grid written by hand (no OctoMap): the half-open
// cells of its header at their exact boundaries, and a NaN or infinite
// coordinate (a diverged simulation's box corner) off the grid.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "terrain/height_grid.hpp"

namespace pab::terrain {
namespace {

// 200 x 200 cells of 1 cm from (-1, -1) m; cell (i, j) reads 1 + i + 1000 j,
// so every cell is told apart from its neighbours and from the floor (0).
HeightGrid numberedGrid() {
  HeightGrid g;
  g.resolution = 0.01;
  g.x0 = -1.0;
  g.y0 = -1.0;
  g.nx = 200;
  g.ny = 200;
  g.top.resize(200 * 200);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) g.top[static_cast<std::size_t>(j * g.nx + i)] = 1.0 + i + 1000.0 * j;
  return g;
}

TEST(HeightGrid, NonFiniteCoordinatesAreOffTheGrid) {
  const HeightGrid g = numberedGrid();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ASSERT_EQ(g.heightAt(0.0, 0.0), 1.0 + 100 + 100000.0);  // the grid itself reads its cells
  // A NaN was cast to an index before (undefined; it read cell (0, 100) here).
  EXPECT_EQ(g.heightAt(nan, 0.0), 0.0);
  EXPECT_EQ(g.heightAt(0.0, nan), 0.0);
  EXPECT_EQ(g.heightAt(nan, nan), 0.0);
  for (const double v : {inf, -inf}) {
    EXPECT_EQ(g.heightAt(v, 0.0), 0.0) << v;
    EXPECT_EQ(g.heightAt(0.0, v), 0.0) << v;
    EXPECT_EQ(g.heightAt(v, v), 0.0) << v;
    EXPECT_EQ(g.heightAt(v, nan), 0.0) << v;
  }
}

TEST(HeightGrid, ExactBoundariesBelongToTheCellTheyOpen) {
  const HeightGrid g = numberedGrid();
  // x = x0 + i r opens cell i, as [x0 + i r, x0 + (i + 1) r) says; 22 of these
  // 201 points fell into cell i - 1 by rounding before.
  for (int i = 0; i <= 200; ++i) {
    const double edge = g.x0 + i * g.resolution;
    const double expected_x = i < 200 ? 1.0 + i + 1000.0 * 50 : 0.0;  // x0 + 200 r is past the last cell
    EXPECT_EQ(g.heightAt(edge, -0.495), expected_x) << "x = " << edge << " (i = " << i << ")";
    const double expected_y = i < 200 ? 1.0 + 50 + 1000.0 * i : 0.0;
    EXPECT_EQ(g.heightAt(-0.495, edge), expected_y) << "y = " << edge << " (j = " << i << ")";
  }
  // Just below a boundary (a millionth of a cell) is still the cell before it.
  EXPECT_EQ(g.heightAt(-1.0 + 0.37 - 1e-8, -0.495), 1.0 + 36 + 1000.0 * 50);
  EXPECT_EQ(g.heightAt(-1.0 - 1e-8, -0.495), 0.0);
}

}  // namespace
}  // namespace pab::terrain
