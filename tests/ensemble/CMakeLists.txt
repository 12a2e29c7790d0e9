# fracdem ensemble (docs/user-guide.md "Ensembles"): the statistics on their own,
# then whole ensembles run locally and under `mpirun -np 2`, a failing
# realisation, a rerun that resumes and an interrupted ensemble continued.
fracdem_add_test(test_ensemble_stats SOURCES test_ensemble_stats.cpp ${PROJECT_SOURCE_DIR}/framework/runner/ensemble_aggregate.cpp)
target_include_directories(test_ensemble_stats PRIVATE ${PROJECT_SOURCE_DIR}/framework/runner)
fracdem_add_test(test_ensemble SOURCES test_ensemble.cpp)
if(FRACDEM_HAVE_MPI)
  # The MPI test fails (it is not skipped) when this build has MPI and mpirun is missing.
  target_compile_definitions(test_ensemble PRIVATE FRACDEM_HAVE_MPI)
endif()
