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
include(cmake/FracdemPlugin.cmake)
add_subdirectory(plugins)
add_subdirectory(models)

if(FRACDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRACDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
