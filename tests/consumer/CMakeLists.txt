# Proves the exported package works: install this build into a temporary prefix, then
# configure, build and run a tiny outside OSG application against it, with this build's
# compiler (and, in a sanitizer build, its runtime: the installed libraries need it).
add_test(NAME ConsumerProject.BuildsAgainstInstallTree
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DLINK_FLAGS=${CAMCTL_SANITIZER_LINK_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake)
set_tests_properties(ConsumerProject.BuildsAgainstInstallTree PROPERTIES TIMEOUT 600)
