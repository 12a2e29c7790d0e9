# Checkpoint, restart and interrupted runs (docs/reliability.md).
fracdem_add_test(test_restart SOURCES test_restart.cpp)
fracdem_add_test(test_checkpoint_file SOURCES test_checkpoint_file.cpp)
# Bit-identical files for 1 and 2 threads on every scene of the test set.
fracdem_add_test(test_threads SOURCES test_threads.cpp)
find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
fracdem_add_test(test_interrupts SOURCES test_interrupts.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
fracdem_add_test(test_resources SOURCES test_resources.cpp)
# Failed writes swept over every write of a run; hostile use of run folders,
# pipes, signals and seeds (docs/reliability.md).
fracdem_add_test(test_write_faults SOURCES test_write_faults.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
fracdem_add_test(test_hostile_use SOURCES test_hostile_use.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
fracdem_add_test(test_extreme_values SOURCES test_extreme_values.cpp)
