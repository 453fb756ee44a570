# The follow and spectator cameras (thesis ch. 3 §4.2-4.3, §3.4): FollowManipulator and
# SpectatorManipulator driven frame by frame in the divided hall (a headless viewer and
# plain advance() loops), and their serializers.
camctl_add_test(test_followcamera
  SOURCES FollowManipulatorTest.cpp SpectatorManipulatorTest.cpp FollowSerializerTest.cpp
  LIBS osgCamCtl Threads::Threads camctl_test_plugins)
