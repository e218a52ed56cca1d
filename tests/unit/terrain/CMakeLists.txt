pab_add_test(terrain_test SOURCES terrain_test.cpp height_grid_test.cpp DEPENDS pab::terrain)
