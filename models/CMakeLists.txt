# Generators, loading devices and analyses of the material models.
fracdem_add_plugin(triangular_lattice generator SOURCES triangular_lattice/triangular_lattice.cpp)
fracdem_add_plugin(square_lattice generator SOURCES square_lattice/square_lattice.cpp)
fracdem_add_plugin(honeycomb_lattice generator SOURCES honeycomb_lattice/honeycomb_lattice.cpp)
fracdem_add_plugin(random_disks generator SOURCES random_disks/random_disks.cpp)
fracdem_add_plugin(random_polygons generator SOURCES random_polygons/random_polygons.cpp)
# The random lattice's geometry (CGAL, slow to compile) is built once and linked
# into both generators that use it and into the tests.
add_library(fracdem_random_lattice STATIC random_lattice/random_lattice.cpp)
set_target_properties(fracdem_random_lattice PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(fracdem_random_lattice PUBLIC fracdem::kernel PRIVATE CGAL::CGAL)
target_include_directories(fracdem_random_lattice PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
fracdem_add_plugin(random_lattice generator SOURCES random_lattice/random_lattice_plugin.cpp LIBRARIES fracdem_random_lattice)
fracdem_add_plugin(transverse_ply generator SOURCES transverse_ply/transverse_ply.cpp)
fracdem_add_plugin(transverse_ply analysis SOURCES transverse_ply/ply_analysis.cpp)
fracdem_add_plugin(wood generator SOURCES wood/wood.cpp)
fracdem_add_plugin(wood analysis SOURCES wood/wood_analysis.cpp)
fracdem_add_plugin(pin loading SOURCES pin/pin.cpp)
# HPFRCC (Wittel et al. "Fracture in HPFRCC"): the random lattice with fibres thrown on it.
fracdem_add_plugin(hpfrcc generator SOURCES hpfrcc/hpfrcc.cpp hpfrcc/fiber_placement.cpp
  LIBRARIES fracdem_random_lattice)
fracdem_add_plugin(hpfrcc analysis SOURCES hpfrcc/hpfrcc_analysis.cpp)

# The ring profile behind the plots of docs/models/wood.md (scripts/study_wood.py).
add_executable(wood_ring_profile wood/ring_profile.cpp)
set_target_properties(wood_ring_profile PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
