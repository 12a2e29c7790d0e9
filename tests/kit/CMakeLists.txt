# The test kit's own tests (framework/testing/, fracdem::testing): its checks
# pass on the kernel's plugins and fail on plugins with the bugs they are for.
# Fixture plugins go to a folder of their own (never the build's plugin folder,
# which ReferenceCoverage requires a case for); the scenes name it in plugin_path:
#   libfracdem_bond_thread_dependent.so   forces from a random stream per thread
#   libfracdem_output_forgetful_rows.so   an output without save()/restore()
#   libfracdem_bond_softening_spring.so   docs/examples/softening_spring, as shipped
#   libfracdem_bond_softening_spring_without_checkpoint.so   the same without save()/restore()
set(KIT_FIXTURES ${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins)
set(kit_fixtures "")
function(fracdem_kit_fixture FAMILY NAME SOURCE)
  set(target kit_fixture_${NAME})
  add_library(${target} MODULE ${SOURCE})
  target_link_libraries(${target} PRIVATE fracdem::kernel OpenMP::OpenMP_CXX)
  target_compile_definitions(${target} PRIVATE ${ARGN})
  set_target_properties(${target} PROPERTIES PREFIX "lib" SUFFIX ".so" OUTPUT_NAME fracdem_${FAMILY}_${NAME}
    LIBRARY_OUTPUT_DIRECTORY ${KIT_FIXTURES} CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  set(kit_fixtures ${kit_fixtures} ${target} PARENT_SCOPE)
endfunction()
set(spring ${PROJECT_SOURCE_DIR}/docs/examples/softening_spring/softening_spring.cpp)
fracdem_kit_fixture(bond thread_dependent fixtures/thread_dependent.cpp)
fracdem_kit_fixture(output forgetful_rows fixtures/forgetful_rows.cpp)
fracdem_kit_fixture(bond softening_spring ${spring})
fracdem_kit_fixture(bond softening_spring_without_checkpoint ${spring} SOFTENING_SPRING_WITHOUT_CHECKPOINT)

fracdem_add_test(test_kit SOURCES test_kit.cpp LIBRARIES fracdem_testing)
target_compile_definitions(test_kit PRIVATE KIT_FIXTURES="${KIT_FIXTURES}")
add_dependencies(test_kit ${kit_fixtures})
