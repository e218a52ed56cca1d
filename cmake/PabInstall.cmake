# Installs every component library, the `pab` command and a CMake package
# config, so another project can find_package(pab) and link pab::<component>.
include(CMakePackageConfigHelpers)
get_property(pab_targets GLOBAL PROPERTY PAB_EXPORTED_TARGETS)
if(pab_targets)
  install(TARGETS ${pab_targets} EXPORT pabTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT pabTargets NAMESPACE pab::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pab)
endif()
configure_package_config_file(cmake/pabConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pabConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pab)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pabConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/pabConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pab)
install(DIRECTORY robots experiments DESTINATION ${CMAKE_INSTALL_DATADIR}/pab)
