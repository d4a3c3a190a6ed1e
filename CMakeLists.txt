cmake_minimum_required(VERSION 3.16)
project(tetfront VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release is -O2 (not CMake's -O3): the project's documented default.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TetfrontDependencies)

option(TETFRONT_BUILD_TESTS "Build the Catch2 tests" ON)
option(TETFRONT_BUILD_PYTHON "Build the Python module (pybind11)" OFF)

file(GLOB_RECURSE TETFRONT_LIB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER TETFRONT_LIB_SOURCES EXCLUDE REGEX "/src/cli/")

add_library(tetfront_lib STATIC ${TETFRONT_LIB_SOURCES})
set_target_properties(tetfront_lib PROPERTIES OUTPUT_NAME tetfront)
target_include_directories(tetfront_lib
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tetfront_lib PUBLIC CGAL::CGAL Boost::boost Threads::Threads)
target_compile_options(tetfront_lib PRIVATE -Wall -Wextra)
add_library(tetfront::tetfront ALIAS tetfront_lib)
# Installed as tetfront::tetfront, the same name as the alias in this tree.
set_target_properties(tetfront_lib PROPERTIES EXPORT_NAME tetfront)

file(GLOB TETFRONT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(tetfront ${TETFRONT_CLI_SOURCES})
target_include_directories(tetfront PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tetfront PRIVATE tetfront_lib)
target_compile_options(tetfront PRIVATE -Wall -Wextra)

include(TetfrontInstall)

if(TETFRONT_BUILD_PYTHON)
  # The module is a shared object that links the static library.
  set_target_properties(tetfront_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
endif()

if(TETFRONT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
