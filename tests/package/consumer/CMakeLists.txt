# An external project that uses an installed tetfront, as a user would:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<tetfront prefix>
cmake_minimum_required(VERSION 3.16)
project(tetfront_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tetfront 0.1 REQUIRED)
# The package test checks that these name the install prefix, not the build tree.
message(STATUS "tetfront_DIR: ${tetfront_DIR}")
message(STATUS "tetfront_EXECUTABLE: ${tetfront_EXECUTABLE}")

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE tetfront::tetfront)
