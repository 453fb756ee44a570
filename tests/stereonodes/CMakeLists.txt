# The stereo node kit (thesis ch. 4 §5-6): DepthRangePass, StereoRig, artist controls and
# their serializers, rendered headless through HeadlessContext.
camctl_add_test(test_stereonodes
  SOURCES DepthRangePassTest.cpp StereoRigTest.cpp GpuControllerTest.cpp ArtistControlTest.cpp
          InFrameControllerTest.cpp
          SerializerTest.cpp ShaderSourceTest.cpp
  LIBS osgCamCtl)
if(TARGET osgdb_serializers_osgcamctl)
  add_dependencies(test_stereonodes osgdb_serializers_osgcamctl)
  target_compile_definitions(test_stereonodes PRIVATE
    CAMCTL_OSG_LIBRARY_DIR="${CAMCTL_OSG_LIBRARY_DIR}")
endif()
