# An out-of-tree fracdem plugin (docs/writing-plugins.md): a bilinear softening
# spring, built against an installed fracdem, and its tests on the installed
# test kit (fracdem::testing, when GoogleTest is there).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<fracdem prefix> && cmake --build build
#   (cd build && ctest)
#   FRACDEM_PLUGIN_PATH=build <prefix>/bin/fracdem run scene.yaml
cmake_minimum_required(VERSION 3.25)
project(softening_spring LANGUAGES CXX)
find_package(fracdem 0.1 REQUIRED OPTIONAL_COMPONENTS testing)
fracdem_add_plugin(softening_spring bond SOURCES softening_spring.cpp)
if(TARGET fracdem::testing)
  enable_testing()
  # The same source without save() and restore(), under another name: the
  # test shows that the kit's restart check catches the lost history.
  fracdem_add_plugin(softening_spring_without_checkpoint bond SOURCES softening_spring.cpp)
  target_compile_definitions(fracdem_bond_softening_spring_without_checkpoint PRIVATE SOFTENING_SPRING_WITHOUT_CHECKPOINT)
  fracdem_add_plugin_test(test_softening_spring SOURCES test_softening_spring.cpp
    PLUGINS fracdem_bond_softening_spring fracdem_bond_softening_spring_without_checkpoint)
endif()
