# The command line (framework/runner/cli.cpp) and the run records: every
# subcommand's help lists every option the application gives it, every option
# is refused where it does not apply, -V, the bounds; run.log, run.json (read
# with nlohmann-json), the ensemble's reading of it; measure.progress and the ETA.
find_package(nlohmann_json 3.10 REQUIRED)
fracdem_add_test(test_cli SOURCES test_cli.cpp test_run_records.cpp LIBRARIES fracdem_cli nlohmann_json::nlohmann_json)
