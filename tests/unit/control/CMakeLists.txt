# One test binary per *_test.cpp file in this folder.
file(GLOB control_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS control_tests)
  get_filename_component(name ${source} NAME_WE)
  pab_add_test(control_${name} SOURCES ${source} DEPENDS pab::control)
endforeach()
