# Images of a run: scripts/render-run (VTK offscreen), the ParaView script and the ParaView
# state file of docs/paraview/ (both skipped, exit 77, where ParaView with Python is not
# installed; FRACDEM_PVPYTHON names a pvpython that is not on PATH).
foreach(mode vtk paraview state)
  add_test(NAME Render.${mode} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_test.sh ${mode})
  set_tests_properties(Render.${mode} PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77
    ENVIRONMENT "FRACDEM_BIN=$<TARGET_FILE:fracdem>;FRACDEM_SOURCE=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1")
endforeach()
