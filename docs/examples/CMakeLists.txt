# Every example of docs/examples/ in one build against an installed fracdem
# (tests/install/out_of_tree.sh builds and runs it). Each folder also builds
# alone: cmake -S docs/examples/<name> -B build -DCMAKE_PREFIX_PATH=<prefix>.
#   cmake -S docs/examples -B build -DCMAKE_PREFIX_PATH=<fracdem prefix> && cmake --build build
#   (cd build && ctest)
cmake_minimum_required(VERSION 3.25)
project(fracdem_examples LANGUAGES CXX)
find_package(fracdem 0.1 REQUIRED COMPONENTS testing)
enable_testing()
foreach(example softening_spring linear_dashpot delayed_rupture symplectic_euler harmonic_shaking bond_damage
                energy_table session_driver)
  add_subdirectory(${example})
endforeach()
