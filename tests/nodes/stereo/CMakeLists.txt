# The stereo node kit (thesis ch. 4 §5-6): DepthRangePass, StereoRig, the GPU and in-frame
# controllers, artist controls and the shader sources, rendered headless through
# HeadlessContext.
camctl_add_test(test_nodes_stereo
  SOURCES DepthRangePassTest.cpp StereoRigTest.cpp GpuControllerTest.cpp ArtistControlTest.cpp
          InFrameControllerTest.cpp ShaderSourceTest.cpp
  LIBS osgCamCtl)
