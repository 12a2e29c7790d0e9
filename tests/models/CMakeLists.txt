# Material models of Wittel et al.'s studies, through the scene loader and the runner's driver.
fracdem_add_test(test_transverse_ply SOURCES test_transverse_ply.cpp)
fracdem_add_test(test_segment_scaling SOURCES test_segment_scaling.cpp)
target_include_directories(test_segment_scaling PRIVATE ${PROJECT_SOURCE_DIR}/models)
fracdem_add_test(test_wood SOURCES test_wood.cpp)
target_include_directories(test_wood PRIVATE ${PROJECT_SOURCE_DIR}/models)
fracdem_add_test(test_hpfrcc SOURCES test_hpfrcc.cpp ${PROJECT_SOURCE_DIR}/models/hpfrcc/fiber_placement.cpp
  LIBRARIES fracdem_random_lattice)
target_include_directories(test_hpfrcc PRIVATE ${PROJECT_SOURCE_DIR}/models)
fracdem_add_test(test_hpfrcc_bending SOURCES test_hpfrcc_bending.cpp)
