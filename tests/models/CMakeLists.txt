# Material models of the seed paper's studies, through the scene loader and the runner's driver.
fracdem_add_test(test_transverse_ply SOURCES test_transverse_ply.cpp)
