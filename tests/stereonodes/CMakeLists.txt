# The stereo node kit (thesis ch. 4 §5-6): DepthRangePass, StereoRig, artist controls and
# their serializers, rendered headless through HeadlessContext.
camctl_add_test(test_stereonodes
  SOURCES DepthRangePassTest.cpp StereoRigTest.cpp GpuControllerTest.cpp ArtistControlTest.cpp
          InFrameControllerTest.cpp
          SerializerTest.cpp ShaderSourceTest.cpp
  LIBS osgCamCtl camctl_test_plugins)
