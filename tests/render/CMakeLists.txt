# Images of a run: scripts/render-run (VTK offscreen) and the ParaView script of
# docs/paraview/ (skipped, exit 77, where ParaView is not installed).
foreach(mode vtk paraview)
  add_test(NAME Render.${mode} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_test.sh ${mode})
  set_tests_properties(Render.${mode} PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
    ENVIRONMENT "FRACDEM_BIN=$<TARGET_FILE:fracdem>;FRACDEM_SOURCE=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1")
endforeach()
