# The Python module fracdem (docs/python.md): the compiled part fracdem._fracdem
# on the public Session API, and the pure-Python package around it.
#
# Build tree: build/<type>/python/fracdem, so PYTHONPATH=build/release/python
# imports it. Install: <prefix>/lib/python3.X/dist-packages/fracdem, where
# Debian's /usr/bin/python3 finds it for the prefix /usr/local.

set(FRACDEM_PY_SOURCES
  fracdem/__init__.py
  fracdem/scenes.py
  fracdem/session.py
  fracdem/run_reader.py
  fracdem/reference.py
  fracdem/sweep.py
  fracdem/study.py
)

pybind11_add_module(fracdem_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/scene.cpp
  src/session.cpp
  src/analysis.cpp
)
set(FRACDEM_PY_BUILD_DIR ${PROJECT_BINARY_DIR}/python/fracdem)
set_target_properties(fracdem_python PROPERTIES
  OUTPUT_NAME _fracdem
  LIBRARY_OUTPUT_DIRECTORY ${FRACDEM_PY_BUILD_DIR}
  BUILD_RPATH "\$ORIGIN/../../lib"
  INSTALL_RPATH "\$ORIGIN/../../..")
target_link_libraries(fracdem_python PRIVATE fracdem::fracdem ${CMAKE_DL_LIBS})

# The pure-Python files next to the compiled module, copied at build time.
set(copied)
foreach(f ${FRACDEM_PY_SOURCES})
  set(dst ${PROJECT_BINARY_DIR}/python/${f})
  add_custom_command(OUTPUT ${dst}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${dst}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f} COMMENT "python/${f}")
  list(APPEND copied ${dst})
endforeach()
add_custom_target(fracdem_python_files ALL DEPENDS ${copied})
add_dependencies(fracdem_python fracdem_python_files)

set(FRACDEM_PY_INSTALL_DIR lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/dist-packages/fracdem)
install(TARGETS fracdem_python LIBRARY DESTINATION ${FRACDEM_PY_INSTALL_DIR})
install(FILES ${FRACDEM_PY_SOURCES} DESTINATION ${FRACDEM_PY_INSTALL_DIR})
