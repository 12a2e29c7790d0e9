# fracdem_add_plugin(NAME FAMILY SOURCES... [LIBRARIES libs...])
# Builds libfracdem_<FAMILY>_<NAME>.so, the file name the kernel looks for,
# with the kernel's flags, into the plugin folder of the build.
function(fracdem_add_plugin NAME FAMILY)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(sources ${ARG_SOURCES} ${ARG_UNPARSED_ARGUMENTS})
  set(target fracdem_${FAMILY}_${NAME})
  add_library(${target} MODULE ${sources})
  target_link_libraries(${target} PRIVATE fracdem::kernel OpenMP::OpenMP_CXX ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME ${target}
    LIBRARY_OUTPUT_DIRECTORY ${FRACDEM_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  set_property(GLOBAL APPEND PROPERTY FRACDEM_PLUGINS ${target})
  install(TARGETS ${target} LIBRARY DESTINATION lib/fracdem/plugins)
endfunction()
