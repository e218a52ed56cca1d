cmake_minimum_required(VERSION 3.25)
project(pab VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Whole-body control of passive-ankled bipeds (Kim et al. 2018)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PAB_BUILD_TESTS "Build the tests (needs GoogleTest and MuJoCo)" ON)
option(PAB_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark and MuJoCo)" ON)

include(GNUInstallDirs)
include(cmake/PabWarnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(octomap REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

# Each component is one library in lib/<name>/ (see README, "Layout").
# A component folder without a CMakeLists.txt yet is skipped, so the tree
# builds at every stage of bring-up.
set(PAB_COMPONENTS common config model qp planner control estimation terrain sim)
foreach(component IN LISTS PAB_COMPONENTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lib/${component}/CMakeLists.txt)
    add_subdirectory(lib/${component})
  endif()
endforeach()

foreach(folder hardware runner)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

if(PAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/PabInstall.cmake)
