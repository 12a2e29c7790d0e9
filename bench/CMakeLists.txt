find_package(benchmark REQUIRED)
add_executable(bench_lattice_step bench_lattice_step.cpp)
target_link_libraries(bench_lattice_step PRIVATE fracdem_kernel_private benchmark::benchmark)
add_executable(bench_bare_loop bench_bare_loop.cpp)
target_link_libraries(bench_bare_loop PRIVATE benchmark::benchmark)
add_executable(bench_beam_step bench_beam_step.cpp)
target_link_libraries(bench_beam_step PRIVATE fracdem_kernel_private benchmark::benchmark)
add_executable(bench_disks_step bench_disks_step.cpp)
target_link_libraries(bench_disks_step PRIVATE fracdem_kernel_private benchmark::benchmark)
add_executable(bench_polygons_step bench_polygons_step.cpp)
target_link_libraries(bench_polygons_step PRIVATE fracdem_kernel_private benchmark::benchmark)
add_executable(bench_accuracy bench_accuracy.cpp)
target_link_libraries(bench_accuracy PRIVATE fracdem_kernel_private)
if(FRACDEM_BUILD_TESTS)
  # Keeps the work-precision program running and checks Verlet's and leapfrog's order 2 (about 7 s).
  add_test(NAME bench_accuracy_quick COMMAND bench_accuracy --quick --check --out ${CMAKE_CURRENT_BINARY_DIR}/accuracy_quick)
  set_tests_properties(bench_accuracy_quick PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)
endif()
# Stability limits, energy drift and stress scenes (issue 5, docs/accuracy.md "Stability").
add_executable(bench_stability bench_stability.cpp)
target_link_libraries(bench_stability PRIVATE fracdem_kernel_private)
get_property(fracdem_all_plugins GLOBAL PROPERTY FRACDEM_PLUGINS)
add_dependencies(bench_stability ${fracdem_all_plugins})
if(FRACDEM_BUILD_TESTS)
  # The quick run with its acceptance checks as the exit status: Verlet's limit
  # within 1 % of 2, Gear5's within 5 % of 0.313, no stress scene in silent NaN.
  add_test(NAME stability_bench_quick
           COMMAND bench_stability --quick --check --out ${CMAKE_CURRENT_BINARY_DIR}/stability_quick)
  set_tests_properties(stability_bench_quick PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 120)
endif()
# Step cost and memory against particle count, 10k to 2.56M (issue 11, docs/scaling.md).
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE fracdem_kernel_private benchmark::benchmark)
