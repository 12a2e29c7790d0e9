# Checkpoint, restart and interrupted runs (docs/reliability.md).
fracdem_add_test(test_restart SOURCES test_restart.cpp)
fracdem_add_test(test_checkpoint_file SOURCES test_checkpoint_file.cpp)
find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
fracdem_add_test(test_interrupts SOURCES test_interrupts.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
fracdem_add_test(test_resources SOURCES test_resources.cpp)
