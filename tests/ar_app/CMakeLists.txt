# camctl-ar, the AR application (thesis ch. 5 §5), run as a real binary. SyntheticCardView.h
# is tests/ar's.
if(NOT TARGET camctl-ar)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
camctl_add_test(test_ar_app SOURCES CamctlArTest.cpp CamctlArVideoTest.cpp CamctlArPhoneClipTest.cpp
  LIBS camctl_ar camctl_test_data)
# The planar-target runs use python3-skimage's photographs (tests/support/SkimageData.h).
target_compile_definitions(test_ar_app PRIVATE CAMCTL_SKIMAGE_DATA_DIR="${CAMCTL_SKIMAGE_DATA_DIR}")
camctl_test_runs_tool(test_ar_app camctl-ar CAMCTL_AR)
# The end-to-end test on the simulated sample video runs the generator itself (a few small
# frames), so it needs no separate fixture; without the generator it is skipped.
camctl_test_runs_tool(test_ar_app make-sample-video CAMCTL_MAKE_SAMPLE_VIDEO)
