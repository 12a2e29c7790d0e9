# The installed fracdem and a plugin built outside the tree against it (issue 9).
add_test(NAME OutOfTree.ExamplePluginBuildsAndRunsAgainstTheInstall
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(OutOfTree.ExamplePluginBuildsAndRunsAgainstTheInstall PROPERTIES TIMEOUT 300)
