# The Python module's tests (pytest, Debian's python3-pytest), one ctest test
# per file so that ctest runs them side by side. They import the module from
# this build tree (PYTHONPATH, as docs/python.md says) and find the runner, the
# scenes and the bad scenes through FRACDEM_BINARY_DIR and FRACDEM_SOURCE_DIR.
file(GLOB FRACDEM_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
foreach(t ${FRACDEM_PYTESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME Python.${name}
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp/${name} ${t}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FRACDEM_BINARY_DIR=${PROJECT_BINARY_DIR};FRACDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1")
endforeach()
