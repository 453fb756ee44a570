# camctl-stereo: the real binary run with fork/exec, its numbers checked against the core.
if(NOT TARGET camctl-stereo)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
camctl_add_test(test_stereocli SOURCES CamctlStereoTest.cpp LIBS camctl_core camctl_test_support)
target_compile_definitions(test_stereocli PRIVATE CAMCTL_STEREO="$<TARGET_FILE:camctl-stereo>")
add_dependencies(test_stereocli camctl-stereo)
