# pab_target_defaults(target): warnings and include root shared by every PAB target.
function(pab_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O2
  # and above (GCC bug 105329); it names libstdc++ code, never ours.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

# pab_add_component(name SOURCES ...): a lib/<name> component library,
# exported as pab::<name>, headers included as "<name>/header.hpp".
function(pab_add_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(pab_${name} ${ARG_SOURCES})
  add_library(pab::${name} ALIAS pab_${name})
  # Unity batches of 8: every file parses Eigen (and its own headers) once
  # per batch instead of once per file; two batches for the larger
  # components, one per core.
  set_target_properties(pab_${name} PROPERTIES EXPORT_NAME ${name} UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_include_directories(pab_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pab>)
  target_link_libraries(pab_${name} PUBLIC ${ARG_DEPENDS})
  pab_target_defaults(pab_${name})
  set_property(GLOBAL APPEND PROPERTY PAB_EXPORTED_TARGETS pab_${name})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pab/${name}
          FILES_MATCHING PATTERN "*.hpp")
endfunction()
