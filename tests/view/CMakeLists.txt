# camctl-view: CLI tests that run the real binary and inspect what it writes, plus unit
# tests of the pieces it is built from (its options; tools/common's camera paths, ImageIO).
if(NOT TARGET camctl-view)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
camctl_add_test(test_view
  SOURCES CamctlViewTest.cpp ViewOptionsTest.cpp CameraPathTest.cpp ImageIOTest.cpp
  LIBS osgCamCtl camctl_view camctl_common ${OpenCV_LIBS} camctl_test_support)
target_compile_definitions(test_view PRIVATE CAMCTL_VIEW="$<TARGET_FILE:camctl-view>")
add_dependencies(test_view camctl-view)
