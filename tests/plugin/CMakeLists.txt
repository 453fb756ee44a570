# The osgDB plugins, loaded from the build tree's plugin folder: the osgCamCtl serializers
# (StereoRig and DepthRangePass, TransitionManipulator, Follow/SpectatorManipulator,
# ColorBalancePass, RoadmapNode) and the osgdb_camroadmap ReaderWriter.
camctl_add_test(test_plugin
  SOURCES StereoRigSerializerTest.cpp TransitionSerializerTest.cpp FollowSerializerTest.cpp
          ColorBalanceSerializerTest.cpp RoadmapPluginTest.cpp
  LIBS osgCamCtl camctl_common ${OpenCV_LIBS} camctl_test_plugins Threads::Threads)
target_compile_definitions(test_plugin PRIVATE
  CAMCTL_SKIMAGE_DATA_DIR="${CAMCTL_SKIMAGE_DATA_DIR}")
