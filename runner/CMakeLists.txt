# The `pab` command. Every file in commands/ adds one subcommand; the rest of
# runner/ is the library pab_runner (experiments, backends, run directories),
# which the runner tests link too.

# Experiments and robots compiled in, regenerated when any of them changes.
file(GLOB embedded_inputs CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/experiments/*.yaml
     ${PROJECT_SOURCE_DIR}/sweeps/*.yaml
     ${PROJECT_SOURCE_DIR}/robots/*/robot.yaml
     ${PROJECT_SOURCE_DIR}/robots/*/*.urdf)
list(SORT embedded_inputs)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp)
list(TRANSFORM embedded_inputs PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE embedded_paths)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_cpp} -DROOT=${PROJECT_SOURCE_DIR}
          "-DFILES=${embedded_inputs}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${embedded_paths} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding experiments and robots"
  VERBATIM)

find_package(nlohmann_json REQUIRED)

# The binary's identity for run.json: `git describe` at every build, into a
# generated file that changes only when the identity does.
set(git_identity_cpp ${CMAKE_CURRENT_BINARY_DIR}/git_identity.cpp)
add_custom_target(pab_git_identity
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${git_identity_cpp} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_identity.cmake
  BYPRODUCTS ${git_identity_cpp}
  VERBATIM)

file(GLOB runner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/backends/*.cpp)
list(REMOVE_ITEM runner_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(pab_runner STATIC ${runner_sources} ${embedded_cpp} ${git_identity_cpp})
add_dependencies(pab_runner pab_git_identity)
target_include_directories(pab_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pab_runner PUBLIC pab::common pab::config nlohmann_json::nlohmann_json
                      CLI11::CLI11)
foreach(component IN ITEMS model qp planner control estimation terrain sim hardware)
  if(TARGET pab_${component})
    target_link_libraries(pab_runner PUBLIC pab::${component})
  endif()
endforeach()
# The generated identity changes with every commit: outside the unity
# batches, so a build after a commit recompiles it alone.
set_source_files_properties(${git_identity_cpp} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/run_directory.cpp PROPERTIES
  COMPILE_DEFINITIONS "PAB_VERSION=\"${PROJECT_VERSION}\";PAB_BUILD_TYPE=\"$<IF:$<CONFIG:>,none,$<CONFIG>>\"")
pab_target_defaults(pab_runner)

file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(pab main.cpp ${command_sources})
target_link_libraries(pab PRIVATE pab_runner)
target_compile_definitions(pab PRIVATE PAB_VERSION="${PROJECT_VERSION}")
pab_target_defaults(pab)
install(TARGETS pab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Each command file includes CLI11, whose inline bodies every translation unit
# compiles again (most of a command file's compile time); the commands compile
# as two unity batches instead, one per core.
set_target_properties(pab PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
# The library likewise (nlohmann/json, yaml-cpp and the schema templates in
# most files), in batches of 8.
set_target_properties(pab_runner PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
