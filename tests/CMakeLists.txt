find_package(Catch2 2.13 REQUIRED)

# Tests mirror src/: tests/<concern>/<name>_test.cpp is one executable
# "<concern>_<name>", linked with a shared Catch2 main.
add_library(tetfront_catch_main STATIC catch_main.cpp)
target_link_libraries(tetfront_catch_main PUBLIC Catch2::Catch2)

set(TETFRONT_DATA_DIR ${CMAKE_SOURCE_DIR}/data)
# The shared corpus sits beside the clone; tests labelled "corpus" skip, and
# say so, when it is absent.
get_filename_component(TETFRONT_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

# tetfront_add_test(<concern> <name> [LABELS l...])
function(tetfront_add_test concern name)
  cmake_parse_arguments(T "" "" "LABELS" ${ARGN})
  set(target ${concern}_${name})
  add_executable(${target} ${concern}/${name}_test.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE tetfront_lib tetfront_catch_main)
  target_compile_definitions(${target} PRIVATE
    TETFRONT_DATA_DIR="${TETFRONT_DATA_DIR}"
    TETFRONT_SHARED_DIR="${TETFRONT_SHARED_DIR}"
    TETFRONT_CLI="$<TARGET_FILE:tetfront>")
  add_dependencies(${target} tetfront)
  add_test(NAME ${target} COMMAND ${target})
  # A hang must fail the run, not stall it.
  set_tests_properties(${target} PROPERTIES TIMEOUT 900)
  if(T_LABELS)
    set_tests_properties(${target} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

file(GLOB TETFRONT_TEST_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
foreach(f ${TETFRONT_TEST_FILES})
  get_filename_component(concern ${f} DIRECTORY)
  get_filename_component(base ${f} NAME_WE)
  string(REGEX REPLACE "_test$" "" name ${base})
  # Files named corpus_*_test.cpp read ../shared/data.
  if(name MATCHES "^corpus_")
    tetfront_add_test(${concern} ${name} LABELS corpus)
  else()
    tetfront_add_test(${concern} ${name})
  endif()
endforeach()

# Tests that are not Catch2 executables: the installed CMake package, and the
# Python module's pytest suite.
add_subdirectory(package)
if(TETFRONT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
