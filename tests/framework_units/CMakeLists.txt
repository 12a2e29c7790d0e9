# Unit tests of kernel internals (private headers under framework/src).
fracdem_add_test(test_broad_phase SOURCES test_broad_phase.cpp)
fracdem_add_test(test_random_disks SOURCES test_random_disks.cpp)
fracdem_add_test(test_random_polygons SOURCES test_random_polygons.cpp)
fracdem_add_test(test_polygon_geometry SOURCES test_polygon_geometry.cpp)
fracdem_add_test(test_crack_clusters SOURCES test_crack_clusters.cpp)
target_include_directories(test_crack_clusters PRIVATE ${PROJECT_SOURCE_DIR}/models)
fracdem_add_test(test_wood_cells SOURCES test_wood_cells.cpp)
target_include_directories(test_wood_cells PRIVATE ${PROJECT_SOURCE_DIR}/models)
fracdem_add_test(test_random_lattice SOURCES test_random_lattice.cpp LIBRARIES fracdem_random_lattice)
target_include_directories(test_random_lattice PRIVATE ${PROJECT_SOURCE_DIR}/models)
# The public driver API from a caller's side (public headers only).
fracdem_add_test(test_session_api SOURCES test_session_api.cpp)
