# Input validation (bad scenes, --set, the runner's exit status) and the plugin
# loader's failure modes.

# Throwaway plugin libraries for test_plugin_loader, in their own folders under
# this build directory (never in the build's plugin folder, so the default
# catalog does not see them):
#   a/ libfracdem_bond_twin.so      valid (version 1.0.0-a)
#      libfracdem_bond_noentry.so   no fracdem_plugin_entry symbol
#      libfracdem_bond_badabi.so    descriptor with abi_version = kAbiVersion + 1
#      libfracdem_bond_misnamed.so  declares bond/other_name
#      libfracdem_integrator_translation_only.so  an integrator without rotations
#   b/ libfracdem_bond_twin.so      valid (version 1.0.0-b): a duplicate of a/'s
#   e/ libfracdem_bond_{nulldesc,nullfields,describethrows,createthrows}.so
#      broken registrations (fixtures/broken_descriptor.cpp)
#   c/ libfracdem_generator_width_chain.so  a chain whose bonds carry widths (test_bond_widths)
#      libfracdem_generator_fiber_pairs.so  separate fibres inclined to the plane (test_fiber_pullout)
set(FIXTURE_ROOT ${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins)
set(input_fixtures "")
# fracdem_input_fixture(TARGET FOLDER FAMILY NAME SOURCE [LINK_KERNEL] [DEFINES ...])
function(fracdem_input_fixture TARGET FOLDER FAMILY NAME SOURCE)
  cmake_parse_arguments(ARG "LINK_KERNEL" "" "DEFINES" ${ARGN})
  add_library(${TARGET} MODULE ${SOURCE})
  if(ARG_LINK_KERNEL)
    target_link_libraries(${TARGET} PRIVATE fracdem::kernel)
  else()  # the header fracdem/plugin.hpp only
    target_include_directories(${TARGET} PRIVATE $<TARGET_PROPERTY:fracdem_kernel,INTERFACE_INCLUDE_DIRECTORIES>)
  endif()
  target_compile_definitions(${TARGET} PRIVATE ${ARG_DEFINES})
  set_target_properties(${TARGET} PROPERTIES
    PREFIX "lib"
    SUFFIX ".so"
    OUTPUT_NAME fracdem_${FAMILY}_${NAME}
    LIBRARY_OUTPUT_DIRECTORY ${FIXTURE_ROOT}/${FOLDER})
  set(input_fixtures ${input_fixtures} ${TARGET} PARENT_SCOPE)
endfunction()

fracdem_input_fixture(input_fixture_a_twin a bond twin fixtures/twin.cpp LINK_KERNEL DEFINES TWIN_VERSION="1.0.0-a")
fracdem_input_fixture(input_fixture_b_twin b bond twin fixtures/twin.cpp LINK_KERNEL DEFINES TWIN_VERSION="1.0.0-b")
fracdem_input_fixture(input_fixture_a_noentry a bond noentry fixtures/no_entry.cpp)
fracdem_input_fixture(input_fixture_a_badabi a bond badabi fixtures/bad_abi.cpp)
fracdem_input_fixture(input_fixture_a_misnamed a bond misnamed fixtures/misnamed.cpp)
fracdem_input_fixture(input_fixture_a_translation a integrator translation_only fixtures/translation_only.cpp)
fracdem_input_fixture(input_fixture_c_width_chain c generator width_chain fixtures/width_chain.cpp LINK_KERNEL)
fracdem_input_fixture(input_fixture_c_fiber_pairs c generator fiber_pairs fixtures/fiber_pairs.cpp LINK_KERNEL)
foreach(broken nulldesc:NULL_DESCRIPTOR nullfields:NULL_FIELDS describethrows:DESCRIBE_THROWS
        createthrows:CREATE_THROWS)
  string(REPLACE ":" ";" parts ${broken})
  list(GET parts 0 name)
  list(GET parts 1 define)
  fracdem_input_fixture(input_fixture_e_${name} e bond ${name} fixtures/broken_descriptor.cpp
    DEFINES BROKEN_${define} BROKEN_NAME="${name}")
endforeach()
fracdem_input_fixture(input_fixture_d_fuse d fracture fuse fixtures/fuse.cpp LINK_KERNEL)
fracdem_input_fixture(input_fixture_d_forgetful d bond forgetful fixtures/forgetful.cpp LINK_KERNEL)

fracdem_add_test(test_bad_scenes test_bad_scenes.cpp)

fracdem_add_test(test_plugin_loader test_plugin_loader.cpp LIBRARIES ${CMAKE_DL_LIBS})
target_compile_definitions(test_plugin_loader PRIVATE
  FIXTURE_ROOT="${FIXTURE_ROOT}"
  FIXTURE_DIR_A="${FIXTURE_ROOT}/a"
  FIXTURE_DIR_B="${FIXTURE_ROOT}/b"
  FIXTURE_DIR_E="${FIXTURE_ROOT}/e")
add_dependencies(test_plugin_loader ${input_fixtures})

fracdem_add_test(test_bond_widths test_bond_widths.cpp)
target_compile_definitions(test_bond_widths PRIVATE FIXTURE_DIR_C="${FIXTURE_ROOT}/c")
add_dependencies(test_bond_widths ${input_fixtures})

# Plugins from outside plugins/: a fracture law with a break cause of its own, a bond law
# with history that saves nothing.
find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
fracdem_add_test(test_plugin_declarations SOURCES test_plugin_declarations.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(test_plugin_declarations PRIVATE FIXTURE_DIR_D="${FIXTURE_ROOT}/d")
add_dependencies(test_plugin_declarations ${input_fixtures})
