# camctl-make-sample-video (thesis ch. 5 §5): the simulated sample video decodes, matches
# its truth sidecar, shows the tags where the truth projects them, and its occlusion masks
# are covered by the hand.
camctl_add_test(test_tools_make_sample_video SOURCES SampleVideoTest.cpp
  LIBS camctl_sim camctl_common camctl_test_data camctl_ar
       opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
target_include_directories(test_tools_make_sample_video SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
camctl_test_runs_tool(test_tools_make_sample_video make-sample-video CAMCTL_MAKE_SAMPLE_VIDEO)
# The --target clips use python3-skimage's photographs (tests/support/SkimageData.h).
target_compile_definitions(test_tools_make_sample_video PRIVATE
  CAMCTL_SKIMAGE_DATA_DIR="${CAMCTL_SKIMAGE_DATA_DIR}")
