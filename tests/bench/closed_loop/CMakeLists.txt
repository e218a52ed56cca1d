# Mercury's closed loop (ODE simulator + control tick) with the closed-loop
# integration tests' harness, linked the same way.
set(harness_dir ${PROJECT_SOURCE_DIR}/tests/integration/closed_loop)
pab_add_benchmark(closed_loop_bench
  SOURCES closed_loop_bench.cpp ${harness_dir}/closed_loop_harness.cpp
          ${PROJECT_SOURCE_DIR}/runner/backends/sim_backend.cpp
  DEPENDS pab::control pab::sim pab::estimation pab::planner pab::model pab::config)
target_include_directories(closed_loop_bench PRIVATE ${PROJECT_SOURCE_DIR}/runner ${harness_dir})
