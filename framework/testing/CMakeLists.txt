# The test kit for plugin authors: fracdem::testing (libfracdem_testing.so and
# the headers fracdem/testing.hpp, fracdem/testing/*.hpp). The library speaks
# only the public driver API (fracdem/session.hpp) and reports what it finds as
# text; the GoogleTest forms are inline in fracdem/testing.hpp, so they land in
# the test program with its one copy of GoogleTest (Debian's is a static library).
# Installed with the kernel and exported in its own file, fracdemTestingTargets.cmake,
# which fracdemConfig.cmake loads when GoogleTest is found.
find_package(GTest)
if(NOT GTest_FOUND)
  message(STATUS "fracdem: GoogleTest not found; the test kit fracdem::testing is not built")
  return()
endif()
# The output replays read the .vtp frames of the vtk output back.
find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)

add_library(fracdem_testing SHARED
  src/checks.cpp
  src/frame.cpp
  src/reference_case.cpp
  src/reference_replay.cpp
  src/scene.cpp)
add_library(fracdem::testing ALIAS fracdem_testing)
set_target_properties(fracdem_testing PROPERTIES EXPORT_NAME testing
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
target_include_directories(fracdem_testing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(fracdem_testing
  PUBLIC fracdem_kernel
  INTERFACE GTest::gtest  # fracdem/testing.hpp: the program links its one copy
  PRIVATE yaml-cpp VTK::IOXML VTK::CommonCore VTK::CommonDataModel)

install(TARGETS fracdem_testing EXPORT fracdemTestingTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/fracdem DESTINATION include)
install(EXPORT fracdemTestingTargets NAMESPACE fracdem:: DESTINATION lib/cmake/fracdem)
