# The transition node kit (thesis ch. 3 §2.2-2.3, §3.1): the GPU occlusion maps
# (OcclusionMapRenderer, synchronous and queued), the motion profile and the
# TransitionManipulator flying planned paths in a headless viewer, and its serializer.
camctl_add_test(test_transitionnodes
  SOURCES MotionProfileTest.cpp OcclusionMapRendererTest.cpp TransitionManipulatorTest.cpp
          TransitionSerializerTest.cpp
  LIBS osgCamCtl Threads::Threads camctl_test_plugins)
