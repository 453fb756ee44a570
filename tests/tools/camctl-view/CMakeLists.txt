# camctl-view: CLI tests that run the real binary and inspect what it writes, plus its
# options (camctl_view's ViewOptions).
if(NOT TARGET camctl-view)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
camctl_add_test(test_tools_camctl_view SOURCES CamctlViewTest.cpp CamctlViewLevelTest.cpp
  ViewOptionsTest.cpp
  LIBS osgCamCtl camctl_levels camctl_view camctl_common ${OpenCV_LIBS} camctl_test_data)
camctl_test_runs_tool(test_tools_camctl_view camctl-view CAMCTL_VIEW)
