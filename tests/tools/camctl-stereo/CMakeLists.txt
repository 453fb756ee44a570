# camctl-stereo: the real binary run with fork/exec, its numbers checked against the core.
if(NOT TARGET camctl-stereo)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
camctl_add_test(test_tools_camctl_stereo SOURCES CamctlStereoTest.cpp
  LIBS camctl_core camctl_test_support)
target_compile_definitions(test_tools_camctl_stereo PRIVATE
  CAMCTL_STEREO="$<TARGET_FILE:camctl-stereo>")
add_dependencies(test_tools_camctl_stereo camctl-stereo)
