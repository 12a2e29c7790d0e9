cmake_minimum_required(VERSION 3.25)
project(fracdem VERSION 0.1.0 LANGUAGES CXX)

# Plane discrete element framework for damage and fracture of composites.
# Layout and design: docs/architecture.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(FRACDEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FRACDEM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FRACDEM_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
if(FRACDEM_NATIVE)
  add_compile_options(-march=native)
endif()
# No errno from sqrt and friends: lets the compiler keep the hot loops branch-free.
add_compile_options(-Wall -Wextra -fno-math-errno)

# Build tree mirrors the installed one: bin/, lib/, lib/fracdem/plugins/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(FRACDEM_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/fracdem/plugins)

find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)

add_subdirectory(framework)
# Versioned sonames: libfracdem.so.N and libfracdem_testing.so.N, N the kernel's binary
# interface version kAbiVersion (framework/include/fracdem/version.hpp), the number that
# changes exactly when a class or struct a plugin or program sees changes layout; the file
# is libfracdem.so.<project version>. Plugins are MODULE libraries, dlopen'd by path and
# never linked: no soname; the kernel checks their ABI version when it loads them.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS framework/include/fracdem/version.hpp)
file(STRINGS framework/include/fracdem/version.hpp FRACDEM_ABI_LINE REGEX "kAbiVersion = [0-9]+")
string(REGEX REPLACE ".*kAbiVersion = ([0-9]+).*" "\\1" FRACDEM_ABI_VERSION "${FRACDEM_ABI_LINE}")
set_target_properties(fracdem_kernel PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${FRACDEM_ABI_VERSION})
if(TARGET fracdem_testing)
  set_target_properties(fracdem_testing PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${FRACDEM_ABI_VERSION})
endif()
# The example scenes and the ParaView views, for users of an installed fracdem.
install(DIRECTORY scenes/ DESTINATION share/fracdem/scenes FILES_MATCHING PATTERN "*.yaml")
install(FILES docs/paraview/fracdem.pvsm docs/paraview/fracdem_view.py DESTINATION share/fracdem/paraview)
include(cmake/FracdemPlugin.cmake)
add_subdirectory(plugins)
add_subdirectory(models)

# The CMake package: find_package(fracdem) gives fracdem::kernel and
# fracdem_add_plugin() for plugins built against an installed fracdem.
include(CMakePackageConfigHelpers)
install(EXPORT fracdemTargets NAMESPACE fracdem:: DESTINATION lib/cmake/fracdem)
configure_package_config_file(cmake/fracdemConfig.cmake.in ${PROJECT_BINARY_DIR}/fracdemConfig.cmake
  INSTALL_DESTINATION lib/cmake/fracdem)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fracdemConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fracdemConfig.cmake ${PROJECT_BINARY_DIR}/fracdemConfigVersion.cmake
  DESTINATION lib/cmake/fracdem)

# The Python module (python/, docs/python.md), for Debian's /usr/bin/python3
# unless PYTHON_EXECUTABLE names another interpreter.
option(FRACDEM_BUILD_PYTHON "Build the Python module (needs pybind11-dev)" ON)
if(FRACDEM_BUILD_PYTHON)
  if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
  endif()
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(python)
endif()

if(FRACDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRACDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
