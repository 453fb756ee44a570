# camctl-make-marker-card (thesis ch. 5 §5): the marker card of media/marker, regenerated
# byte for byte, its tags detected (camctl-ar's MarkerDetector) where card.json says.
# ArMediaTestSupport.h is shared with tests/tools/make-sample-video.
camctl_add_test(test_tools_make_marker_card SOURCES MarkerCardTest.cpp
  LIBS camctl_common camctl_test_data camctl_ar
       opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(test_tools_make_marker_card SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
camctl_test_runs_tool(test_tools_make_marker_card make-marker-card CAMCTL_MAKE_MARKER_CARD)
