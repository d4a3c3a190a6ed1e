# The CMake package test: install into a temporary prefix, then build and run
# the external project consumer/ against it (run_package_test.cmake); with the
# Python module on, also import the installed package and mesh with it.
add_test(NAME package_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test
    -DSURFACE=${TETFRONT_DATA_DIR}/cube_h5.off
    -DGENERATOR=${CMAKE_GENERATOR}
    "-DPYTHON=$<$<BOOL:${TETFRONT_BUILD_PYTHON}>:${TETFRONT_PYTHON_EXECUTABLE}>"
    -DPYTHON_INSTALL_DIR=${TETFRONT_PYTHON_INSTALL_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_package_test.cmake)
set_tests_properties(package_find_package PROPERTIES TIMEOUT 600)
