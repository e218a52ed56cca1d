pab_add_test(planner_test
  SOURCES lip_planner_test.cpp step_map_test.cpp uncertainty_test.cpp alip_state_test.cpp
  DEPENDS pab::planner)

# The `pab analyze uncertainty` command, run as a user runs it.
if(TARGET pab)
  find_package(nlohmann_json REQUIRED)
  pab_add_test(analyze_command_test
    SOURCES analyze_command_test.cpp
    DEPENDS pab::planner nlohmann_json::nlohmann_json)
  target_compile_definitions(analyze_command_test PRIVATE PAB_BINARY="$<TARGET_FILE:pab>")
  add_dependencies(analyze_command_test pab)
endif()

# Its own binary: it replaces the global allocator to count allocations.
pab_add_test(planner_allocation_test
  SOURCES lip_planner_allocation_test.cpp
  DEPENDS pab::planner)
