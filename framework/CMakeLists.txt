# The kernel library (libfracdem.so) and the fracdem runner.
add_library(fracdem_kernel SHARED
  src/assembly.cpp
  src/output_file.cpp
  src/broad_phase.cpp
  src/catalog.cpp
  src/checkpoint.cpp
  src/checkpoint_file.cpp
  src/convex_overlap.cpp
  src/describe.cpp
  src/diagnostics.cpp
  src/dry_run.cpp
  src/dynamic_driver.cpp
  src/families.cpp
  src/folder_lock.cpp
  src/forces.cpp
  src/groups.cpp
  src/health.cpp
  src/json.cpp
  src/measurement.cpp
  src/model_check.cpp
  src/param_parse.cpp
  src/parallel.cpp
  src/pipeline.cpp
  src/plugin_catalog.cpp
  src/plugin_set.cpp
  src/quasi_static.cpp
  src/linear_statics.cpp
  src/one_break_driver.cpp
  src/fire.cpp
  src/reference_pages.cpp
  src/resources.cpp
  src/run_log.cpp
  src/run_progress.cpp
  src/run_recorder.cpp
  src/run_report.cpp
  src/scene.cpp
  src/scene_overrides.cpp
  src/scene_resolved.cpp
  src/scene_schemas.cpp
  src/scene_value.cpp
  src/schema.cpp
  src/session.cpp
  src/simulation.cpp
  src/stability.cpp
  src/stop_conditions.cpp
  src/builtin/loadings.cpp
  src/builtin/viscous_damping.cpp
  src/builtin/walls.cpp)
# The source revision run.json and --version report, refreshed at every build.
add_custom_target(fracdem_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp
  COMMENT "fracdem source revision")
target_sources(fracdem_kernel PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp)
add_dependencies(fracdem_kernel fracdem_revision)
add_library(fracdem::kernel ALIAS fracdem_kernel)
add_library(fracdem::fracdem ALIAS fracdem_kernel)  # the name programs on fracdem/session.hpp link
set_target_properties(fracdem_kernel PROPERTIES OUTPUT_NAME fracdem EXPORT_NAME kernel)
target_include_directories(fracdem_kernel
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# CGAL (header-only; its exact predicates fall back to GMP) decides the sides in
# the polygon overlap geometry; it stays private: no public header names it.
find_package(CGAL REQUIRED)
# run.json is written (and the ensemble reads it) with nlohmann-json, header-only and private.
find_package(nlohmann_json 3.10 REQUIRED)
# Eigen (header-only, private): the sparse LDLT of the one_break driver's linear statics.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
target_link_libraries(fracdem_kernel PUBLIC OpenMP::OpenMP_CXX PRIVATE yaml-cpp CGAL::CGAL nlohmann_json::nlohmann_json
                      Eigen3::Eigen ${CMAKE_DL_LIBS})

# Private kernel headers, for the runner, the tests and the benchmarks only.
add_library(fracdem_kernel_private INTERFACE)
target_include_directories(fracdem_kernel_private INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fracdem_kernel_private INTERFACE fracdem_kernel yaml-cpp)

# The command line (CLI11, header-only) in a library of its own: tests/cli
# derives from the very application what every subcommand's help must list.
find_package(CLI11 2.1 REQUIRED)
add_library(fracdem_cli STATIC runner/cli.cpp runner/ensemble_sweep.cpp runner/ensemble_realization.cpp)
target_include_directories(fracdem_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/runner)
target_link_libraries(fracdem_cli PUBLIC fracdem_kernel CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
add_executable(fracdem runner/main.cpp runner/ensemble.cpp runner/ensemble_aggregate.cpp runner/ensemble_mpi.cpp
                       runner/child_process.cpp)
# The runner is a program on the public API (fracdem/session.hpp, catalog.hpp):
# no private header, no yaml-cpp.
target_link_libraries(fracdem PRIVATE fracdem_kernel fracdem_cli nlohmann_json::nlohmann_json)
# MPI only for `fracdem ensemble` under mpirun (its work queue); without it the
# ensemble runs on the local cores and a run under mpirun is refused clearly.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(fracdem PRIVATE MPI::MPI_CXX)
  target_compile_definitions(fracdem PRIVATE FRACDEM_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  set(FRACDEM_HAVE_MPI ON CACHE INTERNAL "fracdem ensemble has its MPI work queue")
else()
  set(FRACDEM_HAVE_MPI OFF CACHE INTERNAL "fracdem ensemble has its MPI work queue")
  message(STATUS "fracdem: MPI not found; fracdem ensemble runs on the local cores only")
endif()
# The band plots of an ensemble (fracdem ensemble runs it after the statistics).
configure_file(${PROJECT_SOURCE_DIR}/scripts/plot_ensemble.py ${PROJECT_BINARY_DIR}/share/fracdem/plot_ensemble.py COPYONLY)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_ensemble.py DESTINATION share/fracdem)
set_target_properties(fracdem PROPERTIES BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/../lib")

# Installed: the kernel, the public headers (fracdem/*.hpp: the whole plugin API,
# nothing of src/), the runner, and the CMake package (cmake/fracdemConfig.cmake.in)
# for plugins built out of tree with find_package(fracdem).
include(GNUInstallDirs)
install(TARGETS fracdem_kernel EXPORT fracdemTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/fracdem DESTINATION include)
install(TARGETS fracdem RUNTIME DESTINATION bin)
add_subdirectory(testing)  # the test kit for plugin authors, fracdem::testing
