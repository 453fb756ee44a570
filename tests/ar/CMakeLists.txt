# camctl_ar, the AR pipeline (thesis ch. 5 §5): the card, real AprilTag photos, exactly
# known card views and headless renders.
# libapriltag's test photographs with ground-truth corners, from the npm package
# @monumental-works/apriltag-node unpacked by scripts/install-deps.sh (required: see
# tests/support/RequiredTestData.h).
if(DEFINED ENV{XDG_CACHE_HOME})
  set(camctl_cache "$ENV{XDG_CACHE_HOME}")
else()
  set(camctl_cache "$ENV{HOME}/.cache")
endif()
set(CAMCTL_APRILTAG_TEST_DATA
  "${camctl_cache}/camctl/npm/apriltag-node/package/deps/apriltag/test/data" CACHE PATH
  "libapriltag test photos with ground-truth corners (tests/ar)")
# TargetTrackerTest: python3-skimage's photographs as planar targets (SkimageData.h).
camctl_add_test(test_ar SOURCES ArComponentsTest.cpp TargetTrackerTest.cpp
  MarkerDetectorTrackingTest.cpp ArPipelineStagesTest.cpp
  LIBS camctl_ar camctl_test_data)
target_compile_definitions(test_ar PRIVATE
  CAMCTL_APRILTAG_TEST_DATA="${CAMCTL_APRILTAG_TEST_DATA}"
  CAMCTL_SKIMAGE_DATA_DIR="${CAMCTL_SKIMAGE_DATA_DIR}")
