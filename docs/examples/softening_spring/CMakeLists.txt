# An out-of-tree fracdem plugin (docs/writing-plugins.md): a bilinear softening
# spring, built against an installed fracdem.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<fracdem prefix> && cmake --build build
#   FRACDEM_PLUGIN_PATH=build <prefix>/bin/fracdem run scene.yaml
cmake_minimum_required(VERSION 3.25)
project(softening_spring LANGUAGES CXX)
find_package(fracdem 0.1 REQUIRED)
fracdem_add_plugin(softening_spring bond SOURCES softening_spring.cpp)
