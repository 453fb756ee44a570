# camctl-ar, the AR application (thesis ch. 5 §5), run as a real binary. SyntheticCardView.h
# is tests/ar's.
if(NOT TARGET camctl-ar)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
camctl_add_test(test_ar_app SOURCES CamctlArTest.cpp LIBS camctl_ar camctl_test_support)
target_compile_definitions(test_ar_app PRIVATE CAMCTL_AR="$<TARGET_FILE:camctl-ar>")
add_dependencies(test_ar_app camctl-ar)
# The end-to-end test on the simulated sample video runs the generator itself (a few small
# frames), so it needs no separate fixture; without the generator it is skipped.
if(TARGET make-sample-video)
  target_compile_definitions(test_ar_app PRIVATE
    CAMCTL_MAKE_SAMPLE_VIDEO="$<TARGET_FILE:make-sample-video>")
  add_dependencies(test_ar_app make-sample-video)
endif()
