# osgCamCtl basics: the headless rendering context and the scene as collision geometry.
# The node kit's parts have their own folders (planning, stereo, color).
camctl_add_test(test_nodes SOURCES HeadlessContextTest.cpp SceneCollisionTest.cpp
  LIBS osgCamCtl)
