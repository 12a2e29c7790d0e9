# Unit tests of kernel internals (private headers under framework/src).
fracdem_add_test(test_broad_phase SOURCES test_broad_phase.cpp)
target_include_directories(test_broad_phase PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
fracdem_add_test(test_random_disks SOURCES test_random_disks.cpp)
target_include_directories(test_random_disks PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
