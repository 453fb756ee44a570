# camctl-viewer: the real binary headless (--events) and in a real window on an Xvfb server
# of the suite's own, with XTEST input and XGetImage screenshots (issue 16 item 4); its
# bad input; the events format (camctl_viewer's EventScript); the Xvfb fixture itself.
if(NOT TARGET camctl-viewer)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
find_package(X11 REQUIRED)
if(NOT X11_XTest_FOUND)
  message(FATAL_ERROR "camctl-viewer's tests need XTest (libxtst-dev, scripts/install-deps.sh)")
endif()
camctl_add_test(test_tools_camctl_viewer SOURCES
  CamctlViewerErrorsTest.cpp CamctlViewerHeadlessTest.cpp CamctlViewerWindowTest.cpp
  EventScriptTest.cpp XTestInput.cpp XvfbDisplayTest.cpp
  LIBS camctl_viewer camctl_common osgCamCtl ${OpenCV_LIBS} X11::X11 X11::Xtst camctl_test_support)
target_include_directories(test_tools_camctl_viewer PRIVATE ${PROJECT_SOURCE_DIR}/tools/camctl-viewer)
camctl_test_runs_tool(test_tools_camctl_viewer camctl-viewer CAMCTL_VIEWER)
