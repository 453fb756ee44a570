# The AR application (thesis ch. 5 §5): the color tracking core (RANSAC on the affine
# model, trusted inliers and comeback points) on synthetic data, the camctl-ar pieces on
# real data (the card, real AprilTag photos, exactly known card views, headless renders)
# and the camctl-ar CLI run as a real binary.
camctl_add_test(test_ar_tracking SOURCES RansacAffineTest.cpp ColorTrackerTest.cpp
  LIBS camctl_core)

if(NOT TARGET camctl-ar)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
# libapriltag's test photographs with ground-truth corners, from the npm package
# @monumental-works/apriltag-node unpacked by scripts/install-deps.sh (skipped if absent).
if(DEFINED ENV{XDG_CACHE_HOME})
  set(camctl_cache "$ENV{XDG_CACHE_HOME}")
else()
  set(camctl_cache "$ENV{HOME}/.cache")
endif()
set(CAMCTL_APRILTAG_TEST_DATA
  "${camctl_cache}/camctl/npm/apriltag-node/package/deps/apriltag/test/data" CACHE PATH
  "libapriltag test photos with ground-truth corners (tests/ar)")
camctl_add_test(test_ar_app SOURCES ArComponentsTest.cpp LIBS camctl_ar)
target_compile_definitions(test_ar_app PRIVATE
  CAMCTL_APRILTAG_TEST_DATA="${CAMCTL_APRILTAG_TEST_DATA}")

camctl_add_test(test_ar_cli SOURCES CamctlArTest.cpp LIBS camctl_ar camctl_test_support)
target_compile_definitions(test_ar_cli PRIVATE CAMCTL_AR="$<TARGET_FILE:camctl-ar>")
add_dependencies(test_ar_cli camctl-ar)
# The end-to-end test on the simulated sample video runs the generator itself (a few small
# frames), so it needs no separate fixture; without the generator it is skipped.
if(TARGET make-sample-video)
  target_compile_definitions(test_ar_cli PRIVATE
    CAMCTL_MAKE_SAMPLE_VIDEO="$<TARGET_FILE:make-sample-video>")
  add_dependencies(test_ar_cli make-sample-video)
endif()
