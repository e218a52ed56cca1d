// Height grids from OctoMap voxel maps, checked against OctoMap's own point
// lookup (OcTree::search): the grid is built by iterating the leaves, the
// reference scans each column voxel by voxel.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "terrain/octomap_terrain.hpp"

namespace pab::terrain {
namespace {

// Top of the highest occupied voxel above (x, y) by OctoMap's point lookup, 0
// if none (the floor).
double referenceTop(const octomap::OcTree& tree, double x, double y, double max_z) {
  const double r = tree.getResolution();
  double top = 0.0;
  for (double z = 0.5 * r; z < max_z; z += r) {
    const octomap::OcTreeNode* node =
        tree.search(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    if (node != nullptr && tree.isNodeOccupied(node)) top = z + 0.5 * r;
  }
  return top;
}

void expectGridMatchesTree(const HeightGrid& grid, const octomap::OcTree& tree, double half_extent) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-half_extent, half_extent);
  for (int k = 0; k < 2000; ++k) {
    const double x = coordinate(rng), y = coordinate(rng);
    ASSERT_NEAR(grid.heightAt(x, y), referenceTop(tree, x, y, 0.2), 1e-6) << "at " << x << ", " << y;
  }
}

TEST(BumpTerrain, GridAgreesWithOctoMapLookup) {
  BumpTerrainParams p;
  p.max_height = 0.03;
  const auto tree = makeBumpTerrain(p);
  const HeightGrid grid = heightGridFromOcTree(*tree);
  EXPECT_DOUBLE_EQ(grid.resolution, 0.01);
  EXPECT_NEAR(grid.maxHeight(), 0.03, 1e-6);
  expectGridMatchesTree(grid, *tree, 1.2);
}

TEST(BumpTerrain, TilesHaveWholeVoxelHeightsAndTheStartIsClear) {
  BumpTerrainParams p;
  p.max_height = 0.02;
  const HeightGrid grid = heightGridFromOcTree(*makeBumpTerrain(p));
  int raised = 0;
  for (double y = -0.95; y < 1.0; y += 0.1) {
    for (double x = -0.95; x < 1.0; x += 0.1) {
      const double h = grid.heightAt(x, y);
      const double levels = h / p.resolution;
      EXPECT_NEAR(levels, std::round(levels), 1e-6);
      // Every point of a tile reads the tile's height.
      EXPECT_DOUBLE_EQ(grid.heightAt(x - 0.049, y + 0.049), h);
      if (std::abs(x) < 0.3 && std::abs(y) < 0.3) {
        EXPECT_EQ(h, 0.0);  // tiles overlapping the 0.3 m clear square
      }
      raised += h > 0.0;
    }
  }
  // Two of three levels are raised: about 2/3 of the ~300 tiles outside.
  EXPECT_GT(raised, 150);
  EXPECT_LT(raised, 300);
  EXPECT_EQ(grid.heightAt(5.0, 0.0), 0.0);  // off the map: the floor
}

// The tiles cover [-extent/2, extent/2]^2 when the extent is a whole number
// of tiles in decimal but not in doubles: 2.1 / 0.3 = 7.000000000000001 gave
// 8 tiles (out to 1.2 m) before, not 7 (out to 1.05 m).
TEST(BumpTerrain, ExtentOfWholeTilesInDecimalGivesThatManyTiles) {
  BumpTerrainParams p;
  p.extent = 2.1;
  p.tile = 0.3;
  p.max_height = 0.02;
  p.clear_half_width = 0.0;
  const auto tree = makeBumpTerrain(p);
  double min_x = 0, min_y = 0, min_z = 0, max_x = 0, max_y = 0, max_z = 0;
  tree->getMetricMin(min_x, min_y, min_z);
  tree->getMetricMax(max_x, max_y, max_z);
  // Seed 1 raises tiles on all four edges of the 7 x 7 map: its bounds are the extent's.
  EXPECT_NEAR(min_x, -1.05, 1e-6);
  EXPECT_NEAR(max_x, 1.05, 1e-6);
  EXPECT_NEAR(min_y, -1.05, 1e-6);
  EXPECT_NEAR(max_y, 1.05, 1e-6);
  const HeightGrid grid = heightGridFromOcTree(*tree);
  EXPECT_EQ(grid.nx, 210);
  EXPECT_EQ(grid.ny, 210);
}

TEST(BumpTerrain, SeedChangesTheMapAndRepeatsIt) {
  BumpTerrainParams p;
  p.max_height = 0.02;
  const HeightGrid a = heightGridFromOcTree(*makeBumpTerrain(p));
  const HeightGrid b = heightGridFromOcTree(*makeBumpTerrain(p));
  p.seed = 2;
  const HeightGrid c = heightGridFromOcTree(*makeBumpTerrain(p));
  EXPECT_EQ(a.top, b.top);
  EXPECT_NE(a.top, c.top);
}

TEST(TerrainFile, WrittenAndReadBackGivesTheSameGrid) {
  BumpTerrainParams p;
  p.max_height = 0.02;
  const auto tree = makeBumpTerrain(p);
  const std::string path = (std::filesystem::temp_directory_path() / "pab_terrain_test.bt").string();
  writeTerrainFile(*tree, path);
  const auto back = readTerrainFile(path, {"test.yaml", 3, 1});
  const HeightGrid a = heightGridFromOcTree(*tree), b = heightGridFromOcTree(*back);
  EXPECT_EQ(a.nx, b.nx);
  EXPECT_EQ(a.top, b.top);
  std::filesystem::remove(path);
}

TEST(TerrainFile, MissingOrForeignFileIsAnInputErrorAtTheKey) {
  try {
    readTerrainFile("/nonexistent/terrain.bt", {"exp.yaml", 12, 5});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 12);
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
  const std::string path = (std::filesystem::temp_directory_path() / "pab_not_a_map.bt").string();
  std::ofstream(path) << "hello\n";
  EXPECT_THROW(readTerrainFile(path, {"exp.yaml", 12, 5}), InputError);
  std::filesystem::remove(path);
}

TEST(HeightGridFromOcTree, PrunedLeavesCoverAllTheirCells) {
  // A 0.32 m block two voxels high on an aligned corner: OctoMap prunes the
  // full octants into large leaves, which must still fill every cell.
  octomap::OcTree tree(0.01);
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j)
      for (int k = 0; k < 2; ++k)
        tree.updateNode(tree.coordToKey(octomap::point3d(0.005f + 0.01f * static_cast<float>(i),
                                                         0.005f + 0.01f * static_cast<float>(j),
                                                         0.005f + 0.01f * static_cast<float>(k))),
                        true);
  tree.updateInnerOccupancy();
  tree.prune();
  EXPECT_LT(tree.getNumLeafNodes(), 32u * 32u * 2u);  // it did prune
  const HeightGrid grid = heightGridFromOcTree(tree);
  EXPECT_NEAR(grid.heightAt(0.001, 0.001), 0.02, 1e-6);
  EXPECT_NEAR(grid.heightAt(0.319, 0.319), 0.02, 1e-6);
  EXPECT_EQ(grid.heightAt(0.321, 0.1), 0.0);
  EXPECT_EQ(grid.heightAt(-0.001, 0.1), 0.0);
  expectGridMatchesTree(grid, tree, 0.4);
}

TEST(BumpTerrainParams, ProblemsNameTheFieldThatIsNotWholeVoxels) {
  BumpTerrainParams p;
  EXPECT_TRUE(problems(p).empty());
  p.tile = 0.105;
  ASSERT_EQ(problems(p).size(), 1u);
  EXPECT_EQ(problems(p)[0], "tile must be a whole number (>= 1) of voxels");
  p.tile = 0.1;
  p.max_height = 0.015;
  ASSERT_EQ(problems(p).size(), 1u);
  EXPECT_EQ(problems(p)[0].rfind("max_height ", 0), 0u);
  p.max_height = 0.02;
  EXPECT_TRUE(problems(p).empty());
  EXPECT_EQ(wholeVoxels(0.3, 0.01), 30);
  EXPECT_EQ(wholeVoxels(0.305, 0.01), -1);
}

}  // namespace
}  // namespace pab::terrain
