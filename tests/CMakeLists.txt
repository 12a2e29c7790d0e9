find_package(GTest REQUIRED)
include(GoogleTest)

# fracdem_add_test(NAME SOURCES... [LIBRARIES ...]): a GoogleTest program run by ctest.
# Tests find the build's plugins the way the runner does (next to libfracdem.so)
# and get FRACDEM_SOURCE_DIR / FRACDEM_BINARY_DIR for scenes and the runner.
function(fracdem_add_test NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${NAME} PRIVATE fracdem_kernel_private GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  target_include_directories(${NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # harness.hpp
  target_compile_definitions(${NAME} PRIVATE
    FRACDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FRACDEM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  get_property(plugins GLOBAL PROPERTY FRACDEM_PLUGINS)
  add_dependencies(${NAME} fracdem ${plugins})
  # One OpenMP thread unless a test asks for more: ctest runs tests side by side.
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

add_subdirectory(physics)
add_subdirectory(input)
add_subdirectory(scenes)
add_subdirectory(framework_units)
add_subdirectory(models)
add_subdirectory(install)
add_subdirectory(reference)
add_subdirectory(kit)
add_subdirectory(render)
add_subdirectory(reliability)
add_subdirectory(ensemble)
add_subdirectory(cli)
add_subdirectory(fuzz)
if(FRACDEM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
