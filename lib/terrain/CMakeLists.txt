# Terrain for extended tests: OctoMap voxel maps (loaded from .bt files or
# generated) reduced to the height grid the simulator's contacts query.
pab_add_component(terrain
  SOURCES
    bump_terrain.cpp
    height_grid.cpp
    octomap_terrain.cpp
  DEPENDS pab::common octomap octomath)
