# The reference tests (docs/writing-plugins.md, "Reference tests"): every case
# of every family, replayed by the test kit (framework/testing/, fracdem::testing)
# plain, on two threads and restarted; scripts/reference-generate rewrites them.
fracdem_add_test(test_reference SOURCES test_reference.cpp LIBRARIES fracdem_testing)
# A new or edited case relinks the driver, so ctest discovers its test.
file(GLOB_RECURSE reference_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
set_source_files_properties(test_reference.cpp PROPERTIES OBJECT_DEPENDS "${reference_cases}")
