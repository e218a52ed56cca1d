# Valkyrie and Atlas brought up as Mercury was, in stages; each robot is its
# URDF and robot file only (robots/<name>), run by the same code as Mercury.
# humanoid_loop.hpp: the closed loop and stand-up record both tests share.
pab_add_test(humanoid_valkyrie_test SOURCES valkyrie_test.cpp DEPENDS pab_runner LABELS integration)
target_include_directories(humanoid_valkyrie_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
pab_add_test(humanoid_atlas_test SOURCES atlas_test.cpp DEPENDS pab_runner LABELS integration)
