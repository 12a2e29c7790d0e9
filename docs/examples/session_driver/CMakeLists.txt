# A program that drives fracdem through its public API, built against an
# installed fracdem:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<fracdem prefix> && cmake --build build
#   build/session_driver <fracdem prefix>/share/fracdem/examples/tension.yaml  (or any scene)
cmake_minimum_required(VERSION 3.25)
project(session_driver LANGUAGES CXX)
find_package(fracdem REQUIRED)
add_executable(session_driver session_driver.cpp)
target_compile_features(session_driver PRIVATE cxx_std_20)
target_link_libraries(session_driver PRIVATE fracdem::fracdem)
