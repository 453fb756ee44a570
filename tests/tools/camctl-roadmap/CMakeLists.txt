# camctl-roadmap: the CLI run as a real process, and its options.
if(NOT TARGET camctl-roadmap)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
camctl_add_test(test_tools_camctl_roadmap SOURCES CamctlRoadmapTest.cpp RoadmapOptionsTest.cpp
  LIBS camctl_roadmap_cli osgCamCtl ${OpenCV_LIBS} camctl_test_support)
camctl_test_runs_tool(test_tools_camctl_roadmap camctl-roadmap CAMCTL_ROADMAP)
