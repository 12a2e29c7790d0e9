# Checkpoint, restart and interrupted runs (docs/reliability.md).
fracdem_add_test(test_restart SOURCES test_restart.cpp)
fracdem_add_test(test_checkpoint_file SOURCES test_checkpoint_file.cpp)
