# Closed-loop integration tests: the control tick on the simulated Mercury,
# brought up in stages (hung, held by the virtual spring, released).
set(harness closed_loop_harness.cpp ${PROJECT_SOURCE_DIR}/runner/backends/sim_backend.cpp)
set(deps pab::control pab::sim pab::estimation pab::planner pab::model pab::config)  # config: sim_backend.cpp names feet with config::joinNames
foreach(name IN ITEMS hung_tracking standing stepping allocation metrics)
  pab_add_test(closed_loop_${name} SOURCES ${name}_test.cpp ${harness} DEPENDS ${deps} LABELS integration)
  target_include_directories(closed_loop_${name} PRIVATE ${PROJECT_SOURCE_DIR}/runner)
endforeach()
