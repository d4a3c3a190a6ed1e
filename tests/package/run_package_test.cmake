# The CMake package end to end, run by ctest as `cmake -P`:
#   1. cmake --install the build tree into a fresh temporary prefix;
#   2. configure and build tests/package/consumer against that prefix only;
#   3. run the consumer on a bundled surface and the installed CLI.
#   4. when PYTHON is not empty, import the installed Python package and mesh.
# Inputs (-D): BUILD_DIR, CONSUMER_DIR, WORK_DIR, SURFACE, GENERATOR, and
# PYTHON (the interpreter, or empty) with PYTHON_INSTALL_DIR.
foreach(var BUILD_DIR CONSUMER_DIR WORK_DIR SURFACE GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_package_test.cmake needs -D${var}=...")
  endif()
endforeach()

# Runs a command; stops with its output when it fails. The output is in `out`.
function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout
                  ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${ARGN}\n${stdout}\n${stderr}")
  endif()
  message(STATUS "${name}: ok")
  set(out "${stdout}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
run_step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed include/tetfront/tetfront.h include/tetfront/options.h bin/tetfront)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "install did not write ${prefix}/${installed}")
  endif()
endforeach()
file(GLOB_RECURSE configs ${prefix}/*/tetfrontConfig.cmake)
file(GLOB_RECURSE libraries ${prefix}/*/libtetfront.a)
if(NOT configs OR NOT libraries)
  message(FATAL_ERROR "install wrote no tetfrontConfig.cmake or libtetfront.a under ${prefix}")
endif()

# Only the prefix: no package registry, so the build tree cannot be found instead.
run_step("configure consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build
         -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
         -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
string(FIND "${out}" "tetfront_DIR: ${prefix}/" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the consumer did not find tetfront in ${prefix}:\n${out}")
endif()
run_step("build consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_step("run consumer" ${WORK_DIR}/build/consumer ${SURFACE})
message(STATUS "${out}")
run_step("installed CLI" ${prefix}/bin/tetfront --version)
if(NOT out MATCHES "^tetfront [0-9]")
  message(FATAL_ERROR "installed CLI printed: ${out}")
endif()
# (No ';' in the Python code: run_step's arguments are a CMake list.)
if(PYTHON)
  set(package_dir ${prefix}/${PYTHON_INSTALL_DIR})
  run_step("installed Python package" ${CMAKE_COMMAND} -E env PYTHONPATH=${package_dir}
           ${PYTHON} -c "import tetfront\nprint(tetfront.__file__)\nprint(len(tetfront.mesh_file('${SURFACE}')[1]), 'tets')")
  string(FIND "${out}" "${package_dir}/tetfront/__init__.py" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "tetfront was not imported from ${package_dir}:\n${out}")
  endif()
  message(STATUS "${out}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
