# The Python module: the package tetfront (tetfront/__init__.py) around the
# pybind11 extension tetfront._tetfront. Both land in
# ${PROJECT_BINARY_DIR}/python/tetfront, so PYTHONPATH=build/python imports the
# build tree; `cmake --install` puts them in TETFRONT_PYTHON_INSTALL_DIR.

# Debian's interpreter sees Debian's pybind11, numpy, pytest and meshio; a
# python3 that comes first on PATH (pyenv, a venv) may not. Pass
# -DPython3_EXECUTABLE=... to use another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the module and its tests")
endif()
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
# pybind11's config uses the Python3 found above (FindPython mode).
find_package(pybind11 2.6 CONFIG REQUIRED)
# The tests run this interpreter (tests/python).
set(TETFRONT_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")

set(TETFRONT_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/tetfront)
# NO_EXTRAS: no LTO pass (slow on 2 cores, and the module is a thin layer).
pybind11_add_module(_tetfront MODULE NO_EXTRAS
  src/module.cpp src/arrays.cpp src/options_kwargs.cpp
  # The report dict is parsed from the CLI's own --report JSON.
  ${PROJECT_SOURCE_DIR}/src/cli/report.cpp)
target_include_directories(_tetfront PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(_tetfront PRIVATE tetfront_lib)
target_compile_options(_tetfront PRIVATE -Wall -Wextra)
set_target_properties(_tetfront PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TETFRONT_PYTHON_PACKAGE_DIR})
configure_file(tetfront/__init__.py ${TETFRONT_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)

set(TETFRONT_PYTHON_INSTALL_DIR
  lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
  CACHE STRING "Where cmake --install puts the package tetfront, relative to the prefix")
install(TARGETS _tetfront LIBRARY DESTINATION ${TETFRONT_PYTHON_INSTALL_DIR}/tetfront)
install(FILES tetfront/__init__.py DESTINATION ${TETFRONT_PYTHON_INSTALL_DIR}/tetfront)
