# `cmake --install` into a scratch prefix, then build and run a tiny project
# that finds PAB with find_package(pab) and links it, as a user's would.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
          -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS integration TIMEOUT 600)
