find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
fracdem_add_test(test_end_to_end SOURCES test_end_to_end.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)

fracdem_add_test(test_pipeline SOURCES test_pipeline.cpp)

fracdem_add_test(test_docs SOURCES test_docs.cpp)

fracdem_add_test(test_loadings SOURCES test_loadings.cpp)

fracdem_add_test(test_vtk_polygons SOURCES test_vtk_polygons.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)

fracdem_add_test(test_quasi_static SOURCES test_quasi_static.cpp)
fracdem_add_test(test_pin_loading SOURCES test_pin_loading.cpp)
fracdem_add_test(test_family_table SOURCES test_family_table.cpp)

# Every shipped scene's VTK frames read back as ParaView expects them (yaml-cpp reads the scenes).
fracdem_add_test(test_shipped_vtk SOURCES test_shipped_vtk.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel yaml-cpp)
fracdem_add_test(test_fire SOURCES test_fire.cpp)
fracdem_add_test(test_quasi_static_methods SOURCES test_quasi_static_methods.cpp)
