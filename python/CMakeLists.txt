# The `bboe` Python package: the compiled _bboe module (pybind11) beside bboe/__init__.py, in
# ${PROJECT_BINARY_DIR}/python, for /usr/bin/python3 (PYTHONPATH=build/release/python).
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "BBoE: pybind11 not found; Python bindings disabled (apt-get install pybind11-dev python3-dev)")
  return()
endif()
set(BBOE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
pybind11_add_module(bboe_python bboe_module.cc)
target_link_libraries(bboe_python PRIVATE bboe_api)
set_target_properties(bboe_python PROPERTIES OUTPUT_NAME _bboe LIBRARY_OUTPUT_DIRECTORY ${BBOE_PYTHON_DIR}/bboe)
configure_file(bboe/__init__.py ${BBOE_PYTHON_DIR}/bboe/__init__.py COPYONLY)

if(BBOE_BUILD_TESTS)
  add_test(NAME Python.PlansValidatesAndReadsResults
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider --import-mode=importlib ${CMAKE_CURRENT_SOURCE_DIR}/bboe_test.py)
  set_tests_properties(Python.PlansValidatesAndReadsResults PROPERTIES
                       LABELS end_to_end ENVIRONMENT "PYTHONPATH=${BBOE_PYTHON_DIR};BBOE_SOURCE_DIR=${PROJECT_SOURCE_DIR};BBOE_CACHE_DIR=${PROJECT_BINARY_DIR}/bundle-cache;BBOE_EXECUTABLE=$<TARGET_FILE:bboe>")
endif()
