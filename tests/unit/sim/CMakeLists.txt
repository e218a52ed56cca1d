# One test binary per *_test.cpp file in this folder. The model cross-checks
# need pab::model; it is linked when that component exists.
file(GLOB sim_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS sim_tests)
  get_filename_component(name ${source} NAME_WE)
  set(deps pab::sim)
  if(name MATCHES "model" AND TARGET pab::model)
    list(APPEND deps pab::model)
  elseif(name MATCHES "model")
    continue()
  endif()
  pab_add_test(sim_${name} SOURCES ${source} DEPENDS ${deps})
endforeach()
