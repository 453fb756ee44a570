# camctl-make-sample-video (thesis ch. 5 §5): the simulated sample video decodes, matches
# its truth sidecar, shows the tags where the truth projects them, and its occlusion masks
# are covered by the hand.
camctl_add_test(test_tools_make_sample_video SOURCES SampleVideoTest.cpp
  LIBS camctl_sim camctl_common camctl_test_support apriltag::apriltag apriltag::apriltag-utils
       opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
target_include_directories(test_tools_make_sample_video SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
if(TARGET make-sample-video)  # absent with CAMCTL_BUILD_TOOLS=OFF: those tests skip
  target_compile_definitions(test_tools_make_sample_video PRIVATE
    CAMCTL_MAKE_SAMPLE_VIDEO="$<TARGET_FILE:make-sample-video>")
  add_dependencies(test_tools_make_sample_video make-sample-video)
endif()
