find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
fracdem_add_test(test_end_to_end SOURCES test_end_to_end.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
target_include_directories(test_end_to_end PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

fracdem_add_test(test_pipeline SOURCES test_pipeline.cpp)
target_include_directories(test_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

fracdem_add_test(test_docs SOURCES test_docs.cpp)
target_include_directories(test_docs PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

fracdem_add_test(test_loadings SOURCES test_loadings.cpp)
target_include_directories(test_loadings PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
