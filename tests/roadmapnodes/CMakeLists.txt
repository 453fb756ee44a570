# RoadmapNode (thesis ch. 3 §2.1, Fig. 2/3): the node and its visualization rendered
# headless, the osgdb_camroadmap ReaderWriter and the RoadmapNode serializer loaded from
# the build tree's plugin folder, and the camctl-roadmap CLI run as a real process.
camctl_add_test(test_roadmapnodes
  SOURCES RoadmapNodeTest.cpp RoadmapPluginTest.cpp
  LIBS osgCamCtl camctl_test_plugins)

if(TARGET camctl-roadmap)
  camctl_add_test(test_camctl_roadmap SOURCES CamctlRoadmapTest.cpp RoadmapOptionsTest.cpp
    LIBS camctl_roadmap_cli osgCamCtl ${OpenCV_LIBS} camctl_test_support)
  target_compile_definitions(test_camctl_roadmap PRIVATE
    CAMCTL_ROADMAP="$<TARGET_FILE:camctl-roadmap>")
  add_dependencies(test_camctl_roadmap camctl-roadmap)
endif()
