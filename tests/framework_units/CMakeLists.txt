# Unit tests of kernel internals (private headers under framework/src).
fracdem_add_test(test_broad_phase SOURCES test_broad_phase.cpp)
fracdem_add_test(test_random_disks SOURCES test_random_disks.cpp)
fracdem_add_test(test_random_polygons SOURCES test_random_polygons.cpp)
fracdem_add_test(test_polygon_geometry SOURCES test_polygon_geometry.cpp)
