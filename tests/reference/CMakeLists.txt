# The reference-test harness (reference_case.hpp): every case of every family,
# replayed plain and on two threads; scripts/reference-generate rewrites them.
find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
fracdem_add_test(test_reference SOURCES test_reference.cpp reference_case.cpp reference_replay.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
# A new or edited case relinks the driver, so ctest discovers its test.
file(GLOB_RECURSE reference_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
set_source_files_properties(test_reference.cpp PROPERTIES OBJECT_DEPENDS "${reference_cases}")
