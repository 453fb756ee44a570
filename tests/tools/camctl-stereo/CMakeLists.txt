# camctl-stereo: the real binary run with fork/exec, its numbers checked against the core.
if(NOT TARGET camctl-stereo)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
camctl_add_test(test_tools_camctl_stereo SOURCES CamctlStereoTest.cpp
  LIBS camctl_core camctl_test_support)
camctl_test_runs_tool(test_tools_camctl_stereo camctl-stereo CAMCTL_STEREO)
