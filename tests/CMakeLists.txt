find_package(GTest REQUIRED)
find_package(mujoco REQUIRED)
include(GoogleTest)

# pab_add_test(name SOURCES ... DEPENDS ... [LABELS ...] [TIMEOUT s] [COST c]):
# one gtest binary, its cases discovered into ctest (TIMEOUT per case, default
# 1500 s). A high COST makes ctest -j start the case first, so a long one does
# not run alone at the end of a clean clone's first run (no timing data yet).
function(pab_test_target_setup name)
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    PAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  pab_target_defaults(${name})
  target_compile_options(${name} PRIVATE -Winvalid-pch)  # say so if a target cannot use it
endfunction()

# Every test binary parses GoogleTest and Eigen, which is most of a test
# file's compile time; they are parsed once, into a precompiled header owned
# by this never-run binary (built with the same flags as every test, which a
# shared header needs) and reused by each pab_add_test target.
add_executable(pab_test_pch ${CMAKE_CURRENT_SOURCE_DIR}/support/pch_owner.cpp)
pab_test_target_setup(pab_test_pch)
target_link_libraries(pab_test_pch PRIVATE Eigen3::Eigen)
target_precompile_headers(pab_test_pch PRIVATE
  <gtest/gtest.h> <Eigen/Dense> <Eigen/Geometry> <algorithm> <memory> <random> <string> <vector>)

function(pab_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;COST" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  pab_test_target_setup(${name})
  target_precompile_headers(${name} REUSE_FROM pab_test_pch)
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 1500)
  endif()
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                       COST ${ARG_COST})
endfunction()

# Test support compiled once and linked where needed (each was compiled again
# in every binary that listed its sources, which CI's build time paid for).
set(support ${CMAKE_CURRENT_SOURCE_DIR}/support)
add_library(pab_test_random_urdf STATIC ${support}/random_urdf.cpp)
target_link_libraries(pab_test_random_urdf PUBLIC pab::model)
target_include_directories(pab_test_random_urdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
pab_target_defaults(pab_test_random_urdf)
add_library(pab_test_mujoco_reference STATIC ${support}/mujoco_reference.cpp)
target_link_libraries(pab_test_mujoco_reference PUBLIC pab::model mujoco::mujoco urdfdom::urdfdom_model)
target_include_directories(pab_test_mujoco_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
pab_target_defaults(pab_test_mujoco_reference)
if(TARGET pab::sim AND TARGET pab::estimation)
  # The closed-loop harness and the sim backend it drives (integration tests
  # and the closed-loop benchmark). config: sim_backend.cpp names feet with
  # config::joinNames.
  add_library(pab_test_closed_loop_harness STATIC
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/closed_loop/closed_loop_harness.cpp
    ${PROJECT_SOURCE_DIR}/runner/backends/sim_backend.cpp)
  target_link_libraries(pab_test_closed_loop_harness PUBLIC
    pab::control pab::sim pab::estimation pab::planner pab::model pab::config)
  target_include_directories(pab_test_closed_loop_harness PUBLIC
    ${PROJECT_SOURCE_DIR}/runner ${CMAKE_CURRENT_SOURCE_DIR}/integration/closed_loop ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(pab_test_closed_loop_harness PUBLIC PAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  pab_target_defaults(pab_test_closed_loop_harness)
endif()

foreach(folder IN ITEMS unit integration paper)
  file(GLOB subdirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*)
  foreach(dir IN LISTS subdirs)
    if(EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endforeach()

# Benchmarks: one folder per component under bench/, each a Google Benchmark
# binary that measures the reference library (MuJoCo) in the same run.
if(PAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  function(pab_add_benchmark name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} benchmark::benchmark)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE PAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    pab_target_defaults(${name})
  endfunction()
  file(GLOB subdirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/bench/*)
  foreach(dir IN LISTS subdirs)
    if(EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
