# `cmake --install`: the public headers, the static library, the CLI and the
# CMake package (tetfrontConfig.cmake, its version file and the exported
# target tetfront::tetfront).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TETFRONT_CGAL_MIN_VERSION 5.5)
set(TETFRONT_BOOST_MIN_VERSION 1.74)
set(TETFRONT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tetfront)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/tetfront
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tetfront_lib EXPORT tetfrontTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tetfront RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT tetfrontTargets NAMESPACE tetfront:: DESTINATION ${TETFRONT_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tetfrontConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tetfrontConfig.cmake
  INSTALL_DESTINATION ${TETFRONT_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR)
# 0.x: a minor version may break the API, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tetfrontConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tetfrontConfig.cmake
              ${PROJECT_BINARY_DIR}/tetfrontConfigVersion.cmake
        DESTINATION ${TETFRONT_CMAKE_DIR})
