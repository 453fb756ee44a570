# camctl-make-scenes and the sample scenes (media/scenes): the committed files are exactly
# what the program writes, they load, and they hold the layout facts the planning tests
# rely on.
camctl_add_test(test_tools_make_scenes SOURCES SceneFilesTest.cpp SceneFactsTest.cpp
  LIBS osgCamCtl camctl_common camctl_test_data)  # common/SceneLayout.h: the published numbers
camctl_test_runs_tool(test_tools_make_scenes camctl-make-scenes CAMCTL_MAKE_SCENES)
