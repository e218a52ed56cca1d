# Support code (tests/support) comes from the libraries in tests/CMakeLists.txt.
pab_add_test(model_mujoco_test SOURCES mujoco_comparison_test.cpp
  DEPENDS pab_test_mujoco_reference pab_test_random_urdf)
pab_add_test(model_humanoid_urdf_test SOURCES humanoid_urdf_test.cpp DEPENDS pab_test_mujoco_reference)
pab_add_test(model_cross_check_test SOURCES cross_check_test.cpp DEPENDS pab_test_random_urdf)
pab_add_test(model_allocation_test SOURCES allocation_test.cpp DEPENDS pab_test_random_urdf)
pab_add_test(model_urdf_test
  SOURCES urdf_loader_test.cpp
  DEPENDS pab::model)

# `pab model` run as a user would: the built binary, through its path.
pab_add_test(model_command_test SOURCES model_command_test.cpp DEPENDS pab::common)
target_compile_definitions(model_command_test PRIVATE PAB_BINARY="$<TARGET_FILE:pab>")
add_dependencies(model_command_test pab)
