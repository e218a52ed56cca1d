# Valkyrie brought up as Mercury was, in stages; the robot is its URDF and
# robot file only (robots/valkyrie), run by the same code as Mercury.
pab_add_test(humanoid_valkyrie_test SOURCES valkyrie_test.cpp DEPENDS pab_runner LABELS integration)
target_include_directories(humanoid_valkyrie_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
