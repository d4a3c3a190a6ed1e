# The Python module's pytest suite, run by the interpreter the module was
# built for. The corpus test reads ../shared/data and skips without it.
set(TETFRONT_PYTEST_ENVIRONMENT
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  PYTHONDONTWRITEBYTECODE=1
  TETFRONT_DATA_DIR=${TETFRONT_DATA_DIR}
  TETFRONT_SHARED_DIR=${TETFRONT_SHARED_DIR}
  TETFRONT_CLI=$<TARGET_FILE:tetfront>)
# -p no:cacheprovider: no .pytest_cache in the source tree.
set(TETFRONT_PYTEST ${TETFRONT_PYTHON_EXECUTABLE} -m pytest -p no:cacheprovider -q
    -c ${CMAKE_CURRENT_SOURCE_DIR}/pytest.ini ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME python_module COMMAND ${TETFRONT_PYTEST} -m "not corpus")
add_test(NAME python_corpus COMMAND ${TETFRONT_PYTEST} -m corpus -rs)
set_tests_properties(python_module python_corpus PROPERTIES
  ENVIRONMENT "${TETFRONT_PYTEST_ENVIRONMENT}" TIMEOUT 900)
set_tests_properties(python_corpus PROPERTIES LABELS corpus)
