# Command-level tests: the built `pab` binary, run in temporary directories
# outside the source tree.
pab_add_test(pab_command_test SOURCES pab_command_test.cpp DEPENDS nlohmann_json::nlohmann_json
             LABELS integration)
target_compile_definitions(pab_command_test PRIVATE PAB_BINARY="$<TARGET_FILE:pab>")
add_dependencies(pab_command_test pab)

# Robot files that do not fit their URDF or the sim backend: refused before a run.
pab_add_test(robot_validation_test SOURCES robot_validation_test.cpp LABELS integration)
target_compile_definitions(robot_validation_test PRIVATE PAB_BINARY="$<TARGET_FILE:pab>")
add_dependencies(robot_validation_test pab)

# Backend hardware end to end: `pab bridge` (the simulated robot behind the UDP
# protocol) and `pab run` in two processes.
if(TARGET pab::hardware)
  pab_add_test(hardware_command_test SOURCES hardware_command_test.cpp
               DEPENDS pab::hardware nlohmann_json::nlohmann_json LABELS integration)
  target_compile_definitions(hardware_command_test PRIVATE PAB_BINARY="$<TARGET_FILE:pab>")
  add_dependencies(hardware_command_test pab)
endif()

# `pab sweep`: grid points as `pab run` makes them, robot keys through
# generated robot files, bad input refused before anything is written.
pab_add_test(sweep_command_test SOURCES sweep_command_test.cpp DEPENDS nlohmann_json::nlohmann_json
             LABELS integration)
target_compile_definitions(sweep_command_test PRIVATE PAB_BINARY="$<TARGET_FILE:pab>")
add_dependencies(sweep_command_test pab)

# run.json's "git" is read at every build, not at configure time (needs git,
# as the build's identity does; without it the identity is "unknown").
find_package(Git QUIET)
if(GIT_FOUND)
  add_test(NAME git_identity
    COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/runner/cmake/git_identity.cmake
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/git-identity-work
            -P ${CMAKE_CURRENT_SOURCE_DIR}/git_identity_check.cmake)
  set_tests_properties(git_identity PROPERTIES LABELS integration TIMEOUT 60)
endif()

# Bad input and failed writes at the command line: the message, the exit
# status, and nothing half-written.
pab_add_test(pab_errors_test SOURCES pab_errors_test.cpp DEPENDS nlohmann_json::nlohmann_json
             LABELS integration)
target_compile_definitions(pab_errors_test PRIVATE PAB_BINARY="$<TARGET_FILE:pab>")
add_dependencies(pab_errors_test pab)
