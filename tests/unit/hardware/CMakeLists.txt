# One test binary per *_test.cpp file in this folder (allocation_test replaces
# the global allocator, so it must stay a binary of its own). Built as
# pab_add_test builds a binary, but discovered with the prefix "hardware." so
# `ctest -R hardware` selects these cases (gtest suite names are CamelCase and
# ctest -R is case-sensitive).
if(NOT TARGET pab::hardware)
  return()
endif()
file(GLOB hardware_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS hardware_tests)
  get_filename_component(name ${source} NAME_WE)
  set(target hardware_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE pab::hardware GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  pab_target_defaults(${target})
  gtest_discover_tests(${target} TEST_PREFIX "hardware." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS unit TIMEOUT 60)
endforeach()
