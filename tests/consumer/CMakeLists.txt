# Proves the exported package works: install this build into a temporary prefix, then
# configure, build and run a tiny outside OSG application against it.
add_test(NAME ConsumerProject.BuildsAgainstInstallTree
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake)
set_tests_properties(ConsumerProject.BuildsAgainstInstallTree PROPERTIES TIMEOUT 600)
