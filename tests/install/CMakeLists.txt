# The installed fracdem, and the examples of docs/examples built outside the tree
# against it: a plugin of each family with its tests on the installed test kit
# (fracdem::testing), and a program on the public driver API (issues 9 and 20).
add_test(NAME OutOfTree.ExamplesBuildRunAndPassTheirTestsAgainstTheInstall
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# It builds its own project on two cores: it may not share them with other tests.
set_tests_properties(OutOfTree.ExamplesBuildRunAndPassTheirTestsAgainstTheInstall PROPERTIES TIMEOUT 600
  PROCESSORS 2)
