# Install rules and the CMake package: `find_package(particula)` gives particula::<module> for
# every module (particula::core, particula::sph, ...), with their dependencies found again by
# particulaConfig.cmake.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PARTICULA_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/particula")

# particula_install_module(<target>): the module's library into lib/, exported as
# particula::<module>.
function(particula_install_module target)
  install(TARGETS ${target} EXPORT particula-targets
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
endfunction()

# The public headers, the export set and the package files; called once, after every module.
function(particula_install_package)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/particula"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(EXPORT particula-targets NAMESPACE particula:: FILE particulaTargets.cmake
          DESTINATION "${PARTICULA_CMAKE_DIR}")
  configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/particulaConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/particulaConfig.cmake" INSTALL_DESTINATION "${PARTICULA_CMAKE_DIR}")
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/particulaConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/particulaConfig.cmake"
                "${PROJECT_BINARY_DIR}/particulaConfigVersion.cmake"
          DESTINATION "${PARTICULA_CMAKE_DIR}")
endfunction()
